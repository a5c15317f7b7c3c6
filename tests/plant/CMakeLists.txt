set(SIMRIP_TEST_LIBS simrip_plant simrip_robot SQLite::SQLite3)
simrip_test(simrip_plant_tests
  plant_test.cpp
  head_camera_test.cpp
  user_test.cpp
  truth_log_test.cpp
)
set(SIMRIP_TEST_LIBS simrip_scenarios)
simrip_test(simrip_scenario_tests
  tabletop_scenarios_test.cpp
  scenario_behaviour_test.cpp
  occlusion_camera_test.cpp
)
