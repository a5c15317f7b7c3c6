# SimRip — simrip_tabletop: recording the simulated tabletop. The plant's sensors fed through
# perception into the recorder, clients' robot commands carried out by Ripley's controller,
# and the one registry of built-in scenarios, scripted and tabletop.
add_library(simrip_tabletop
  plant_feed.cpp
  tabletop_source.cpp
  robot_commands.cpp
  placement.cpp
  scenario_registry.cpp
  scenario_recording.cpp
  command_log.cpp
  episode_replay.cpp
)
target_include_directories(simrip_tabletop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_tabletop PUBLIC simrip_recorder simrip_scenarios simrip_scripted simrip_ports nlohmann_json::nlohmann_json)
