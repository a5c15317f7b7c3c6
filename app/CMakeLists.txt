# SimRip — the `simrip` command line: each subcommand wires the libraries below into one job
# (record, serve, demo, ingest, analyze, say, chat). The only folder that may include all.
add_executable(simrip
  main.cpp
  cli_options.cpp
  cli_scenarios.cpp
  cli_record.cpp
  cli_serve.cpp
  cli_demo.cpp
  cli_ingest.cpp
  cli_analyze.cpp
  cli_language.cpp
  stop_signal.cpp
)
target_include_directories(simrip PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip PRIVATE simrip_server simrip_tabletop simrip_analysis simrip_language CLI11::CLI11)
