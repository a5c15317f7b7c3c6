# SimRip — the small soak: three seeded random tabletops, twenty commands each, in lock-step.
set(SIMRIP_TEST_LIBS simrip_soak SQLite::SQLite3)
simrip_test(simrip_soak_tests
  random_tabletop_test.cpp
  reach_map_test.cpp
  soak_report_test.cpp
  soak_test.cpp
  placement_judge_test.cpp
  placement_trials_test.cpp
  grasp_trials_test.cpp
)
