# SimRip — simrip_scripted: the scripted scenarios, inputs written as code that feed the mental
# model directly, with no plant and no sensing.
add_library(simrip_scripted
  scenario_parts.cpp
  scripted_scenario.cpp
)
target_include_directories(simrip_scripted PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_scripted PUBLIC simrip_world)
