// SimRip tests — one SQLite connection: a file another connection holds locked a moment is
// waited for (a reader polling a file as a recorder makes it made the recorder fail).
#include "database/database.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

TEST(DatabaseTest, AFileAnotherConnectionHoldsLockedIsWaitedForNotFailed) {
  const testing::TempEpisodePath path("database-lock");
  Database holder(path.path(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  holder.Exec("CREATE TABLE t (x INTEGER)");
  holder.SetPragma("user_version", 7);
  holder.Exec("BEGIN EXCLUSIVE");  // no other connection may read until it commits
  std::thread release([&holder] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    holder.Exec("COMMIT");
  });
  Database reader(path.path(), SQLITE_OPEN_READONLY);
  std::string version;
  EXPECT_NO_THROW(version = reader.Pragma("user_version"));
  release.join();
  EXPECT_EQ(version, "7");
}

}  // namespace
}  // namespace simrip
