# SimRip — simrip_database: one owned SQLite connection and prepared statements, the SQL layer
# that the episode store (schema/) and the plant's truth log share; it knows nothing of worlds.
add_library(simrip_database
  database.cpp
  statement.cpp
)
target_include_directories(simrip_database PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_database PUBLIC SQLite::SQLite3)
