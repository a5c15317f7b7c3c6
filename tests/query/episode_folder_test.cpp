// SimRip — listing a folder's candidate episode files: name order, SQLite's sidecars and ground
// truth left out, a folder that cannot be listed named.
#include "query/episode_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

TEST(EpisodeFolderTest, ListsRegularFilesInNameOrderWithoutSidecarsOrGroundTruth) {
  testing::TempFolder folder("simrip-episode-folder");
  for (const char* name : {"b.db", "a.db", "a.db-wal", "a.db-shm", "orphan.db-wal", "a.truth.db", "notes.txt"}) {
    std::ofstream(folder / name) << "x";
  }
  std::filesystem::create_directory(folder / "inner");
  const auto listed = ListEpisodeFolder(folder.path());
  ASSERT_TRUE(listed) << listed.error();
  // A -wal without its file is no sidecar: it is left for the caller to find not an episode.
  EXPECT_EQ(listed->candidates, (std::vector<std::filesystem::path>{folder / "a.db", folder / "b.db",
                                                                     folder / "notes.txt", folder / "orphan.db-wal"}));
  ASSERT_EQ(listed->notes.size(), 1u);
  EXPECT_EQ(listed->notes[0], SkippedNote(folder / "a.truth.db", "ground truth beside a tabletop episode, not an episode"));
  EXPECT_EQ(listed->notes[0].rfind("skipped ", 0), 0u);
}

TEST(EpisodeFolderTest, AFolderThatCannotBeListedIsNamed) {
  testing::TempFolder folder("simrip-episode-folder");
  const auto listed = ListEpisodeFolder(folder / "missing");
  ASSERT_FALSE(listed);
  EXPECT_NE(listed.error().find((folder / "missing").string() + ": cannot list the folder"), std::string::npos)
      << listed.error();
}

}  // namespace
}  // namespace simrip
