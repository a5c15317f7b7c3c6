# SimRip — simrip_schema: the SQLite episode store, with its SQL migrations compiled in.

# The migrations, in version order: the file for version N must be named N_*.sql (zero-padded).
set(SIMRIP_SCHEMA_MIGRATIONS
  sql/001_initial.sql
  sql/002_scene.sql
  sql/003_commands.sql
)

# Embed each migration's text as a raw string literal in a generated source, so the library
# carries its schema and the .sql files stay the single source of truth.
set(SIMRIP_MIGRATION_ENTRIES "")
set(version 0)
foreach(file IN LISTS SIMRIP_SCHEMA_MIGRATIONS)
  math(EXPR version "${version} + 1")
  get_filename_component(name "${file}" NAME)
  string(REGEX MATCH "^[0-9]+" prefix "${name}")
  if(NOT prefix EQUAL version)
    message(FATAL_ERROR "schema/${file}: migration ${version} must be named like ${version}_name.sql")
  endif()
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${file}" sql)
  string(FIND "${sql}" ")simrip_sql" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "schema/${file} contains the raw-string delimiter )simrip_sql")
  endif()
  string(APPEND SIMRIP_MIGRATION_ENTRIES
    "    {${version}, \"${name}\", R\"simrip_sql(${sql})simrip_sql\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endforeach()
configure_file(migrations_sql.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/migrations_sql.cpp" @ONLY)

add_library(simrip_schema
  store_errors.cpp
  file_probe.cpp
  migrations.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/migrations_sql.cpp"
  input_chunk.cpp
  episode_writer.cpp
  episode_reader.cpp
)
target_link_libraries(simrip_schema PUBLIC simrip_world simrip_database)
