# The scripted scenarios drive Ripley through control/, so they sit apart from the plant.
add_library(simrip_scenarios
  tabletop_scenario.cpp
  user_actions.cpp
  scene_actions.cpp
  layout.cpp
  tabletop_scenarios.cpp
  drag.cpp
  roll_out.cpp
  look_around.cpp
  occlusion.cpp
  weigh.cpp
  crowd.cpp
  user_moves.cpp
  glance_and_drag.cpp
  grounding.cpp
  scene_file.cpp
  scene_reader.cpp
  scene_checks.cpp
  scene_writer.cpp
)
target_include_directories(simrip_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_scenarios PUBLIC simrip_plant simrip_control PRIVATE nlohmann_json::nlohmann_json)
