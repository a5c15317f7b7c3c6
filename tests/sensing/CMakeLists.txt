# SimRip — tests of sensing: colour models, regions, features, projection, the Objecter, the
# user's head from skin colour and from the face cascade; against plant truth.
set(SIMRIP_TEST_LIBS simrip_sensing simrip_tabletop)
simrip_test(simrip_sensing_tests
  background_colours_test.cpp
  exposure_test.cpp
  regions_test.cpp
  region_features_test.cpp
  colour_models_test.cpp
  colour_split_test.cpp
  table_projection_test.cpp
  crowd_perception_test.cpp
  assignment_test.cpp
  objecter_2d_test.cpp
  objecter_scenes_test.cpp
  user_head_test.cpp
  face_detector_test.cpp
  frame_decode_test.cpp
)
