# SimRip — simrip_analysis: batch historical analysis over many episode files.
add_library(simrip_analysis batch.cpp)
target_include_directories(simrip_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_analysis PUBLIC simrip_server)
