set(SIMRIP_TEST_LIBS simrip_query simrip_recorder)
simrip_test(simrip_query_tests
  episode_clock_test.cpp
  state_reconstructor_test.cpp
  episode_queries_test.cpp
)
