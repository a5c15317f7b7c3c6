set(SIMRIP_TEST_LIBS simrip_query simrip_tabletop)
simrip_test(simrip_query_tests
  episode_clock_test.cpp
  state_reconstructor_test.cpp
  episode_queries_test.cpp
  viewer_test.cpp
  relations_test.cpp
  relations_truth_test.cpp
  grounding_scene_model_test.cpp
  mental_drawing_test.cpp
  what_if_test.cpp
  episode_library_test.cpp
  episode_folder_test.cpp
)
