add_library(simrip_recorder
  recorder.cpp
  scenario_recording.cpp
  scenario_catalog.cpp
  plant_feed.cpp
  tabletop_source.cpp
  ingest_source.cpp
  robot_commands.cpp
)
target_link_libraries(simrip_recorder PUBLIC simrip_world simrip_perception simrip_schema simrip_scenarios)
target_compile_definitions(simrip_recorder PRIVATE SIMRIP_VERSION="${PROJECT_VERSION}")
