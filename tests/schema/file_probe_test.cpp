// SimRip — tests for schema/file_probe.hpp: what is decided before SQLite opens a file.
#include "schema/file_probe.hpp"

#include <gtest/gtest.h>

#include "episode_fixtures.hpp"
#include "database/database.hpp"

namespace simrip {
namespace {

using Code = StoreError::Code;

// A plain (rollback-journal) SQLite file of `rows` rows of 1000 bytes: about rows / 4 pages.
void MakeSqlite(const std::filesystem::path& path, int rows) {
  Database db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.Exec("CREATE TABLE t (b BLOB)");
  for (int i = 0; i < rows; ++i) db.Exec("INSERT INTO t VALUES (randomblob(1000))");
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(FileProbeTest, MissingFileIsNotFound) {
  testing::TempFolder dir;
  const auto error = ProbeEpisodeFile(dir / "missing.sqlite");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->code, Code::kNotFound);
  EXPECT_NE(error->message.find("missing.sqlite"), std::string::npos);
}

TEST(FileProbeTest, DirectoriesEmptyFilesAndOtherFormatsAreNotEpisodes) {
  testing::TempFolder dir;
  WriteText(dir / "empty", "");
  WriteText(dir / "text", "SQLite format 2 -- a near miss, and long enough to hold a header.....");
  WriteText(dir / "short", "hello");
  for (const auto& path : {dir.path(), dir / "empty", dir / "text", dir / "short"}) {
    const auto error = ProbeEpisodeFile(path);
    ASSERT_TRUE(error.has_value()) << path;
    EXPECT_EQ(error->code, Code::kNotAnEpisode) << path;
  }
}

TEST(FileProbeTest, WholeSqliteFilePasses) {
  testing::TempFolder dir;
  MakeSqlite(dir / "db", 40);
  EXPECT_FALSE(ProbeEpisodeFile(dir / "db").has_value());
}

TEST(FileProbeTest, TruncatedFilesAreCorrupt) {
  testing::TempFolder dir;
  MakeSqlite(dir / "db", 40);
  const auto size = std::filesystem::file_size(dir / "db");
  ASSERT_GT(size, 8 * 4096u);
  // Inside the header, inside the first page, at a page boundary halfway, and mid-page.
  for (std::size_t keep : {std::size_t{60}, std::size_t{3000}, size / 2 / 4096 * 4096,
                           size / 2 + 100}) {
    testing::CopyPrefix(dir / "db", dir / "cut", keep);
    const auto error = ProbeEpisodeFile(dir / "cut");
    ASSERT_TRUE(error.has_value()) << keep;
    EXPECT_EQ(error->code, Code::kCorrupt) << keep;
    EXPECT_NE(error->message.find("truncated"), std::string::npos) << error->message;
  }
}

TEST(FileProbeTest, PageCountIsNotTrustedWhileAWalHoldsFrames) {
  // A recorder killed mid-checkpoint leaves a main file shorter than its header says, with
  // the WAL that completes it: SQLite recovers that, so the probe must not call it corrupt.
  testing::TempFolder dir;
  MakeSqlite(dir / "db", 40);
  testing::CopyPrefix(dir / "db", dir / "cut", 4 * 4096);
  WriteText(dir / "cut-wal", std::string(4096 + 32, 'w'));
  EXPECT_FALSE(ProbeEpisodeFile(dir / "cut").has_value());
  // A part-page is damage whatever lies beside it.
  testing::CopyPrefix(dir / "db", dir / "cut", 4 * 4096 + 10);
  const auto error = ProbeEpisodeFile(dir / "cut");
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->code, Code::kCorrupt);
}

}  // namespace
}  // namespace simrip
