# One test executable per folder; each test file mirrors a source file.
function(simrip_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${SIMRIP_TEST_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(world)
add_subdirectory(schema)
add_subdirectory(query)
add_subdirectory(recorder)
add_subdirectory(server)
add_subdirectory(cli)
