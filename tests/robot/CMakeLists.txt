set(SIMRIP_TEST_LIBS simrip_robot)
simrip_test(simrip_robot_tests
  arm_model_test.cpp
  kinematics_test.cpp
  dynamics_test.cpp
  inverse_kinematics_test.cpp
  vantage_test.cpp
)
