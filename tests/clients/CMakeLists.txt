# SimRip tests — the clients: clients/python/simrip_client.py against real simrip servers.
# Each test module is one ctest test, PythonClient<Name>, run with
# the built simrip as $SIMRIP (the default target builds it; a missing binary marks the tests
# not run) and the client's folder on PYTHONPATH.
find_package(Python3 3.11 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 >= 3.11 not found: the Python client's tests are skipped")
  return()
endif()

set(simrip_python_client_tests
  Queries test_queries
  Errors test_errors
  Episodes test_episodes
  Commands test_commands
  Frames test_frames
  Example test_example
)
while(simrip_python_client_tests)
  list(POP_FRONT simrip_python_client_tests name module)
  add_test(NAME PythonClient${name}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(PythonClient${name} PROPERTIES
    ENVIRONMENT "SIMRIP=$<TARGET_FILE:simrip>;PYTHONPATH=${PROJECT_SOURCE_DIR}/clients/python;PYTHONDONTWRITEBYTECODE=1"
    REQUIRED_FILES $<TARGET_FILE:simrip>
    TIMEOUT 300)
endwhile()
