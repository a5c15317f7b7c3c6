set(SIMRIP_TEST_LIBS simrip_world simrip_tabletop)
simrip_test(simrip_world_tests
  types_test.cpp
  codec_test.cpp
  self_image_test.cpp
  world_test.cpp
  world_restore_test.cpp
  held_object_test.cpp
)
