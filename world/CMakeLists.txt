add_library(simrip_world
  types.cpp
  world_state.cpp
  event.cpp
  codec.cpp
  ode_runtime.cpp
  body_state.cpp
  self_image.cpp
  ordered_pairs.cpp
  contact_pass.cpp
  held_object.cpp
  world.cpp
)
target_include_directories(simrip_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_world PUBLIC simrip_robot PkgConfig::ODE Eigen3::Eigen Threads::Threads)
