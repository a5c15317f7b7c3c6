# SimRip — simrip_soak: the seeded soak of the robot acting on random tabletops in lock-step,
# every command measured against the truth. For the test suite's small soak and bench/'s full one.
add_library(simrip_soak
  random_tabletop.cpp
  command_mix.cpp
  soak_session.cpp
  soak_run.cpp
  soak_report.cpp
  reach_map.cpp
  reach_report.cpp
  pushed_off.cpp
  placement_judge.cpp
  plant_trial.cpp
  placement_trials.cpp
  placement_report.cpp
  grasp_trials.cpp
  grasp_report.cpp
)
target_include_directories(simrip_soak PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_soak PUBLIC simrip_evaluation simrip_tabletop simrip_server)
