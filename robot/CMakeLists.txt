add_library(simrip_robot
  arm_model.cpp
  kinematics.cpp
  dynamics.cpp
  inverse_kinematics.cpp
  vantage.cpp
)
target_include_directories(simrip_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_robot PUBLIC Eigen3::Eigen)
