// SimRip — tests for database/statement.hpp and database/database.hpp: binding, reading, resetting.
#include "database/statement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

Database Memory() { return Database(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE); }

TEST(StatementTest, BoundValuesComeBackExactly) {
  Database db = Memory();
  db.Exec("CREATE TABLE t (i INTEGER, r REAL, s TEXT, b BLOB, n)");
  Statement insert(db, "INSERT INTO t VALUES (?1, ?2, ?3, ?4, ?5)");
  const std::string text("a\0b", 3);
  const std::vector<std::uint8_t> blob = {0, 255, 7};
  insert.Run(std::numeric_limits<std::int64_t>::min(), 0.1 + 0.2, text, blob, std::nullopt);
  insert.Run(std::uint64_t{0xfedcba9876543210ULL}, std::nextafter(1.0, 2.0), std::string_view(""),
             std::vector<std::uint8_t>{}, std::optional<int>(5));

  Statement select(db, "SELECT i, r, s, b, n, typeof(b) FROM t ORDER BY rowid");
  auto row = select.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Int(0), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(row.Real(1), 0.1 + 0.2);
  EXPECT_EQ(row.Text(2), text);
  const auto got = row.Blob(3);
  EXPECT_EQ(std::vector<std::uint8_t>(got.begin(), got.end()), blob);
  EXPECT_TRUE(row.IsNull(4));
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(static_cast<std::uint64_t>(row.Int(0)), 0xfedcba9876543210ULL);
  EXPECT_EQ(row.Real(1), std::nextafter(1.0, 2.0));  // the last bit survives
  EXPECT_EQ(row.Text(2), "");
  EXPECT_TRUE(row.Blob(3).empty());
  EXPECT_EQ(row.Text(5), "blob");  // an empty blob stays a blob, not NULL
  EXPECT_EQ(row.Int(4), 5);
  EXPECT_FALSE(row.Next());
}

TEST(StatementTest, QueryCopiesItsArguments) {
  Database db = Memory();
  Statement select(db, "SELECT ?1 || '!'");
  auto row = select.Query(std::string(1000, 'x'));  // the temporary is gone before Next()
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Text(0), std::string(1000, 'x') + "!");
}

TEST(StatementTest, FailuresThrowWithSqliteCodeAndMessage) {
  Database db = Memory();
  try {
    Statement bad(db, "SELECT * FROM missing_table");
    FAIL() << "prepared a statement on a missing table";
  } catch (const SqliteError& error) {
    EXPECT_EQ(error.code & 0xff, SQLITE_ERROR);
    EXPECT_NE(std::string(error.what()).find("missing_table"), std::string::npos);
  }
  db.Exec("CREATE TABLE t (k INTEGER PRIMARY KEY)");
  Statement insert(db, "INSERT INTO t VALUES (?1)");
  insert.Run(1);
  try {
    insert.Run(1);
    FAIL() << "inserted a duplicate key";
  } catch (const SqliteError& error) {
    EXPECT_EQ(error.code, SQLITE_CONSTRAINT_PRIMARYKEY);
  }
  insert.Run(2);  // the failed run left the statement reusable
  Statement count(db, "SELECT count(*) FROM t");
  auto row = count.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Int(0), 2);
}

TEST(StatementTest, FinishedCursorReleasesItsSnapshot) {
  testing::TempFolder dir;
  const auto path = dir / "wal.sqlite";
  Database writer(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  EXPECT_EQ(writer.Pragma("journal_mode = WAL"), "wal");
  writer.Exec("CREATE TABLE t (k INTEGER); INSERT INTO t VALUES (1)");

  Database reader(path, SQLITE_OPEN_READONLY);
  Statement count(reader, "SELECT count(*) FROM t");
  {
    auto row = count.Query();
    ASSERT_TRUE(row.Next());
    EXPECT_EQ(row.Int(0), 1);
  }
  writer.Exec("INSERT INTO t VALUES (2)");
  // Had the cursor kept the statement un-reset, the reader would still see one row.
  auto row = count.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Int(0), 2);
}

TEST(DatabaseTest, OpenFailureNamesTheProblem) {
  testing::TempFolder dir;
  try {
    Database db(dir / "no" / "such" / "dir.sqlite", SQLITE_OPEN_READONLY);
    FAIL() << "opened a file in a missing directory";
  } catch (const SqliteError& error) {
    EXPECT_EQ(error.code & 0xff, SQLITE_CANTOPEN);
  }
}

TEST(DatabaseTest, SetPragmaTakesEffect) {
  Database db = Memory();
  db.SetPragma("user_version", 42);
  EXPECT_EQ(db.Pragma("user_version"), "42");
}

}  // namespace
}  // namespace simrip
