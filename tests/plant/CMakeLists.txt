set(SIMRIP_TEST_LIBS simrip_plant simrip_robot SQLite::SQLite3)
simrip_test(simrip_plant_tests
  plant_test.cpp
  head_camera_test.cpp
  user_test.cpp
  truth_log_test.cpp
  grip_weld_test.cpp
)
set(SIMRIP_TEST_LIBS simrip_scenarios simrip_tabletop)
simrip_test(simrip_scenario_tests
  tabletop_scenarios_test.cpp
  scenario_behaviour_test.cpp
  occlusion_camera_test.cpp
  scene_file_test.cpp
  scene_reader_test.cpp
  scene_checks_test.cpp
  scene_writer_test.cpp
  scene_scenario_test.cpp
  grounding_scene_test.cpp
)
# The example scene files in docs/scenes/, each loaded by the tests.
target_compile_definitions(simrip_scenario_tests PRIVATE SIMRIP_SCENES_DIR="${PROJECT_SOURCE_DIR}/docs/scenes")
