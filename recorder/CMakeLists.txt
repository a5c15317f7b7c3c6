add_library(simrip_recorder
  recorder.cpp
  scenario_recording.cpp
)
target_link_libraries(simrip_recorder PUBLIC simrip_world simrip_schema)
target_compile_definitions(simrip_recorder PRIVATE SIMRIP_VERSION="${PROJECT_VERSION}")
