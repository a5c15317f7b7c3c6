// SimRip — scene files on disk: named after the file, refused when missing, a directory or too
// large, and every example in docs/scenes loads, validates and round-trips.
#include "plant/scenarios/scene_file.hpp"

#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

#include "tests/plant/scene_samples.hpp"

namespace simrip {
namespace {

using namespace scene_testing;  // NOLINT: the shared scenes of these tests

class SceneFileOnDiskTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           Cat({"simrip_scene_file_test_", testing::UnitTest::GetInstance()->current_test_info()->name()});
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(std::string_view file_name, std::string_view text) const {
    const std::filesystem::path path = dir_ / file_name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(SceneFileOnDiskTest, NamesTheSceneAfterTheFileUnlessItNamesItself) {
  const std::expected<Scene, SceneError> unnamed = LoadSceneFile(Write("my_table.json", WithObject(kBlockA)));
  ASSERT_TRUE(unnamed) << unnamed.error().message();
  EXPECT_EQ(unnamed->name, "my_table");
  const std::expected<Scene, SceneError> named = LoadSceneFile(Write("other.json", WithRoot(R"("name": "own")")));
  ASSERT_TRUE(named) << named.error().message();
  EXPECT_EQ(named->name, "own");
}

TEST_F(SceneFileOnDiskTest, RefusesAMissingFile) {
  const std::expected<Scene, SceneError> scene = LoadSceneFile(dir_ / "absent.json");
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "", "no scene file '");
  EXPECT_NE(scene.error().reason.find("absent.json"), std::string::npos) << scene.error().message();
}

TEST_F(SceneFileOnDiskTest, RefusesADirectory) {
  const std::expected<Scene, SceneError> scene = LoadSceneFile(dir_);
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "", "is a directory");
}

TEST_F(SceneFileOnDiskTest, RefusesAFileLargerThanTheLimit) {
  // Valid JSON padded with spaces past the limit: refused for its size before it is parsed.
  const std::string text = Cat({WithObject(kBlockA), std::string(kMaxSceneFileBytes, ' ')});
  const std::expected<Scene, SceneError> scene = LoadSceneFile(Write("huge.json", text));
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "", "is larger than 1048576 bytes");
  EXPECT_NE(scene.error().reason.find("huge.json"), std::string::npos) << scene.error().message();
}

TEST_F(SceneFileOnDiskTest, ReadsAFileRightAtTheLimit) {
  const std::string json = WithObject(kBlockA);
  const std::string text = Cat({json, std::string(kMaxSceneFileBytes - json.size(), ' ')});
  const std::expected<Scene, SceneError> scene = LoadSceneFile(Write("full.json", text));
  EXPECT_TRUE(scene) << scene.error().message();
}

TEST_F(SceneFileOnDiskTest, ABadFileStillNamesTheField) {
  const std::expected<Scene, SceneError> scene = LoadSceneFile(Write("bad.json", WithRoot(R"("seconds": -1)")));
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "seconds", "-1 is not a usable episode length");
}

TEST(SceneFileTest, EveryExampleLoadsValidatesAndRoundTrips) {
  int examples = 0;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(SIMRIP_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++examples;
    const std::expected<Scene, SceneError> scene = LoadSceneFile(entry.path());
    ASSERT_TRUE(scene) << scene.error().message();
    EXPECT_FALSE(ValidateScene(*scene));
    EXPECT_FALSE(scene->objects.empty());
    ExpectRoundTrip(*scene);
  }
  EXPECT_GE(examples, 4);
}

}  // namespace
}  // namespace simrip
