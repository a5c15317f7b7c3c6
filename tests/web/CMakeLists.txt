# SimRip tests — the inspector page in a real browser (simrip_web_tests): the `simrip` binary
# records a live demo while headless Chromium, driven over the DevTools protocol, uses the page.
set(SIMRIP_TEST_LIBS simrip_server simrip_tabletop Boost::headers)
simrip_test(simrip_web_tests
  ${PROJECT_SOURCE_DIR}/tests/cli/child_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/http_client.cpp
  chromium_process.cpp
  cdp_session.cpp
  inspector_page_test.cpp
)
# The test spawns the binary it is about: build it first and tell the test where it is.
add_dependencies(simrip_web_tests simrip)
set(SIMRIP_WEB_ARTIFACTS "${CMAKE_BINARY_DIR}/artifacts")
file(MAKE_DIRECTORY "${SIMRIP_WEB_ARTIFACTS}")
target_compile_definitions(simrip_web_tests PRIVATE
  SIMRIP_EXECUTABLE="$<TARGET_FILE:simrip>"
  SIMRIP_ARTIFACTS_DIR="${SIMRIP_WEB_ARTIFACTS}")
