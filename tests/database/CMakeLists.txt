# SimRip — tests for database/: the SQLite connection and prepared statements.
set(SIMRIP_TEST_LIBS simrip_database)
simrip_test(simrip_database_tests
  database_test.cpp
  statement_test.cpp
)
