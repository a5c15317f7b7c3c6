# SimRip — simrip_server: the HTTP/JSON server (pure handler, sessions, listener).

# The OpenAPI document lives as JSON for editing and review; it is compiled into the library
# so the served document is always the one the tests checked.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json SIMRIP_OPENAPI_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS openapi.json)
configure_file(openapi.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi.cpp @ONLY)

add_library(simrip_server
  endpoint_table.cpp
  api_endpoints.cpp
  endpoint_support.cpp
  endpoint_world.cpp
  endpoint_frames.cpp
  endpoint_server.cpp
  endpoint_events.cpp
  endpoint_relations.cpp
  endpoint_render.cpp
  endpoint_simulate.cpp
  endpoint_commands.cpp
  endpoint_world_track.cpp
  viewer_params.cpp
  errors.cpp
  handler.cpp
  http_server.cpp
  http_session.cpp
  json_body.cpp
  json_views.cpp
  live_options.cpp
  live_session.cpp
  listener.cpp
  query_string.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi.cpp
)
target_include_directories(simrip_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_server
  PUBLIC simrip_query simrip_ports nlohmann_json::nlohmann_json Boost::headers spdlog::spdlog Threads::Threads
  PRIVATE simrip_web)
