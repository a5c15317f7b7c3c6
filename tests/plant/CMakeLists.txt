set(SIMRIP_TEST_LIBS simrip_plant simrip_robot)
simrip_test(simrip_plant_tests
  plant_test.cpp
  head_camera_test.cpp
)
