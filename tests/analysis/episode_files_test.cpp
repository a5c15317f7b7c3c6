// SimRip tests — analysis/episode_files: folders expanded in name order, ground truth and
// sidecars left out, missing paths failed, each file once.
#include "analysis/episode_files.hpp"

#include <gtest/gtest.h>

#include "tests/analysis/analysis_support.hpp"

namespace simrip {
namespace {

using analysis_testing::TempFolder;
using analysis_testing::WriteFile;

TEST(EpisodeFiles, ListsFoldersAndFilesInPathOrder) {
  TempFolder folder("simrip-episode-files");
  const auto& root = folder.path();
  std::filesystem::create_directories(root / "lib" / "nested");
  for (const char* name : {"lib/b.db", "lib/a.db", "lib/a.db-wal", "lib/t.truth.db", "lib/nested/c.db", "z.db", "notes.txt"}) {
    WriteFile(root / name, "x");
  }
  const std::vector<std::filesystem::path> paths = {root / "z.db", root / "lib", root / "lib" / "b.db",
                                                    root / "missing.db"};
  const EpisodeFileList list = ListEpisodeFiles(paths);
  ASSERT_EQ(list.files.size(), 4u);
  EXPECT_EQ(list.files[0].path, root / "lib" / "a.db");
  EXPECT_TRUE(list.files[0].from_folder);
  EXPECT_EQ(list.files[1].path, root / "lib" / "b.db");
  EXPECT_FALSE(list.files[1].from_folder) << "named as well as found: answered as the named file";
  EXPECT_EQ(list.files[2].path, root / "missing.db");
  EXPECT_FALSE(list.files[2].from_folder) << "a missing path fails when it is opened";
  EXPECT_EQ(list.files[3].path, root / "z.db");
  ASSERT_EQ(list.notes.size(), 1u);
  EXPECT_EQ(list.notes[0], "skipped " + (root / "lib" / "t.truth.db").string() +
                               ": ground truth beside a tabletop episode, not an episode");
  EXPECT_TRUE(list.failures.empty());
}

}  // namespace
}  // namespace simrip
