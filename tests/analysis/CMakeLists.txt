# SimRip tests — analysis/: query lines and files, the episode list, answers through the handler,
# the writers, progress, the parallel batch, and `simrip analyze` run as a child process.
set(SIMRIP_TEST_LIBS simrip_analysis simrip_tabletop)
simrip_test(simrip_analysis_tests
  ../cli/child_process.cpp
  analyze_cli_test.cpp
  batch_test.cpp
  csv_layout_test.cpp
  csv_writer_test.cpp
  episode_answers_test.cpp
  episode_files_test.cpp
  jsonl_writer_test.cpp
  progress_test.cpp
  query_file_test.cpp
  query_line_test.cpp
)
# The command-line test spawns the binary it is about: build it first and tell the test where it is.
add_dependencies(simrip_analysis_tests simrip)
target_compile_definitions(simrip_analysis_tests PRIVATE SIMRIP_EXECUTABLE="$<TARGET_FILE:simrip>")
