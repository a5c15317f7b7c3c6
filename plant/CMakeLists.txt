add_library(simrip_plant
  plant.cpp
  plant_contacts.cpp
  grip_weld.cpp
  user_body.cpp
  user_script.cpp
  true_drawing.cpp
  head_camera.cpp
  truth_log.cpp
)
target_include_directories(simrip_plant PUBLIC ${PROJECT_SOURCE_DIR})
# simrip_world for world/ode_runtime only: one ODE initialisation and one lock around ODE's
# global random seed for the whole process, shared with the mental model's worlds.
target_link_libraries(simrip_plant PUBLIC simrip_robot simrip_render PkgConfig::ODE PRIVATE simrip_world simrip_database)
add_subdirectory(scenarios)
