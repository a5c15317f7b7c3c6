# SimRip — tests of perception: the 3-D Objecter on hand-made percepts, the pipeline and the
# coupled loop against plant truth.
set(SIMRIP_TEST_LIBS simrip_perception simrip_tabletop simrip_query)
simrip_test(simrip_perception_tests
  colour_names_test.cpp
  vision_test.cpp
  objecter_3d_test.cpp
  cover_test.cpp
  tabletop_accuracy_test.cpp
  robot_motion_test.cpp
  shadow_accuracy_test.cpp
)
