# SimRip — tests for schema/: one test file per source file, plus shared fixtures.
set(SIMRIP_TEST_LIBS simrip_schema SQLite::SQLite3)
simrip_test(simrip_schema_tests
  episode_rows_test.cpp
  store_errors_test.cpp
  input_chunk_test.cpp
  file_probe_test.cpp
  migrations_test.cpp
  episode_writer_test.cpp
  episode_reader_test.cpp
)
