# SimRip — tests of the evaluation library: the truth read back, matching, visibility, scoring, reach.
set(SIMRIP_TEST_LIBS simrip_evaluation)
simrip_test(simrip_evaluation_tests
  matching_test.cpp
  truth_file_test.cpp
  visibility_test.cpp
  command_score_test.cpp
  reach_test.cpp
)
