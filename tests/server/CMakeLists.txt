# SimRip — tests of the HTTP server: the pure handler with a fake QueryService, then sockets.
set(SIMRIP_TEST_LIBS simrip_server)
simrip_test(simrip_server_tests
  fake_query_service.cpp
  errors_test.cpp
  endpoint_events_test.cpp
  endpoint_relations_test.cpp
  endpoint_render_test.cpp
  endpoint_simulate_test.cpp
  endpoint_commands_test.cpp
  endpoint_world_track_test.cpp
  live_session_test.cpp
  handler_test.cpp
  handler_regression_test.cpp
  http_server_test.cpp
  json_views_test.cpp
  openapi_test.cpp
  query_string_test.cpp
  endpoint_table_test.cpp
)
