# SimRip — simrip_analysis: batch historical analysis, every query of a file over many episode
# files in parallel, answered by the API's own handler (simrip analyze).
add_library(simrip_analysis
  analysis_query.cpp
  answer_writer.cpp
  batch.cpp
  csv_layout.cpp
  csv_writer.cpp
  episode_answers.cpp
  episode_files.cpp
  jsonl_writer.cpp
  progress.cpp
  query_file.cpp
  query_line.cpp
  request_target.cpp
)
target_include_directories(simrip_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_analysis PUBLIC simrip_server nlohmann_json::nlohmann_json Threads::Threads)
