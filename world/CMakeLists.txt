add_library(simrip_world
  types.cpp
  event.cpp
  codec.cpp
  kinematics.cpp
  world.cpp
  scripted_scenario.cpp
)
target_include_directories(simrip_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_world PUBLIC PkgConfig::ODE Eigen3::Eigen Threads::Threads)
