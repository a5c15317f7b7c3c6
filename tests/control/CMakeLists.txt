set(SIMRIP_TEST_LIBS simrip_control simrip_plant)
simrip_test(simrip_control_tests
  min_jerk_test.cpp
  arm_controller_test.cpp
  procedures_test.cpp
  look_at_test.cpp
  grip_test.cpp
  grip_room_test.cpp
  crowded_table_test.cpp
  attempts_test.cpp
  hand_watch_test.cpp
  head_room_test.cpp
  tall_neighbours_test.cpp
)
