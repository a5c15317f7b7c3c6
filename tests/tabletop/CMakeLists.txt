# SimRip — tests of the tabletop side of recording: the plant fed through perception into the
# recorder, and clients' commands carried out by the robot, checked against the plant's truth.
set(SIMRIP_TEST_LIBS simrip_tabletop simrip_query SQLite::SQLite3)
simrip_test(simrip_tabletop_tests
  tabletop_recording_test.cpp
  robot_commands_test.cpp
  robot_commands_grounding_test.cpp
  lock_step_test.cpp
  command_replay_test.cpp
  placement_test.cpp
  tabletop_source_test.cpp
)
