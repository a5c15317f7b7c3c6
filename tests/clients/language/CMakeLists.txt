# SimRip tests — the language-grounding client.
# No server: utterances to their structure, colour regions, plans.
set(SIMRIP_TEST_LIBS simrip_language)
simrip_test(simrip_language_unit_tests
  colour_regions_test.cpp
  planner_test.cpp
  tokenizer_test.cpp
  parser_references_test.cpp
  parser_commands_test.cpp
  parser_questions_test.cpp
)

# Against real demos: the client over HTTP, the plant's truth checked after the robot acts.
# Each demo runs in lock-step (simrip demo --lock-step): time passes only while the robot acts
# or the client waits, so the tick a command lands on does not depend on the machine's load.
set(SIMRIP_TEST_LIBS simrip_language SQLite::SQLite3)
simrip_test(simrip_language_tests
  ${PROJECT_SOURCE_DIR}/tests/cli/child_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/http_client.cpp
  tabletop_demo.cpp
  headline_test.cpp
  grounding_words_test.cpp
  cli_language_test.cpp
  robot_acts_test.cpp
  history_words_test.cpp
)
add_dependencies(simrip_language_tests simrip)
target_compile_definitions(simrip_language_tests PRIVATE SIMRIP_EXECUTABLE="$<TARGET_FILE:simrip>")
