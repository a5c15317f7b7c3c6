# SimRip tests — end to end: the real recorder, store, queries and handler in one process
# (simrip_end_to_end_tests), and the real `simrip` binary driven from outside (simrip_cli_tests).
set(SIMRIP_TEST_LIBS simrip_server simrip_tabletop)
simrip_test(simrip_end_to_end_tests
  end_to_end_test.cpp
)

set(SIMRIP_TEST_LIBS simrip_server simrip_tabletop SQLite::SQLite3)
simrip_test(simrip_cli_tests
  child_process.cpp
  http_client.cpp
  cli_record_test.cpp
  cli_serve_test.cpp
  cli_demo_test.cpp
  cli_ingest_test.cpp
  cli_foreign_frames_test.cpp
)
# The tests spawn the binary they are about: build it first and tell them where it is.
add_dependencies(simrip_cli_tests simrip)
target_compile_definitions(simrip_cli_tests PRIVATE SIMRIP_EXECUTABLE="$<TARGET_FILE:simrip>"
                                                   SIMRIP_FOREIGN_FRAMES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/foreign_frames")
