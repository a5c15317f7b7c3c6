// SimRip — writing scenes as scene files: the JSON reads back as the same scene, defaults left out.
#include "plant/scenarios/scene_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/plant/scene_samples.hpp"

namespace simrip {
namespace {

using namespace scene_testing;  // NOLINT: the shared scenes of these tests

TEST(SceneFileTest, RoundTripsNamedAndRgbColoursSizesAndVelocity) {
  Scene scene;
  scene.name = "mixed";
  scene.description = "named and RGB colours";
  scene.seconds = 12.25;
  scene.seat = -0.35;
  scene.look_at = {0.1, 0.2, 0.0};
  scene.objects = {
      Object("blue cube", PlantShape::kBlock, Eigen::Vector3d::Constant(0.05), TokenColour("blue"), 0.2, {-0.15, 0.12}),
      Object("odd bar", PlantShape::kBlock, {0.04, 0.2, 0.03}, TrueColour{"", {1, 128, 255}}, 0.3, {0.1, -0.3}),
      Object("launched", PlantShape::kBall, Eigen::Vector3d::Constant(0.06), TokenColour("purple"), 0.05,
             {0.2, 0.3}, {-0.5, 0.1, 0.0}),
      // Numbers with no short decimal form must come back bit for bit.
      Object("thirds", PlantShape::kBall, Eigen::Vector3d::Constant(0.1 / 3.0), TrueColour{"", {0, 0, 0}}, 1.0 / 3.0,
             {-1.0 / 7.0, 0.45 - 0.1 / 6.0}),
  };
  ExpectRoundTrip(scene);
}

TEST(SceneFileTest, RoundTripsEveryActionKind) {
  Scene scene = OneBlockScene();
  scene.seconds = 30.0;
  scene.objects.push_back(BlueBlock("b", -0.15, 0.2));
  scene.actions = {
      Timed(Kind::kUserWait, 1.5),
      Moving(Kind::kPush, "a", {-0.1, 0.0}, 0.35, 2.0),  // the default speed
      Moving(Kind::kPush, "a", {-0.2, 0.0}, 0.5, 4.0),
      Moving(Kind::kDrag, "b", {0.3, 0.2}, 0.15, 6.0),  // the default speed
      Moving(Kind::kDrag, "b", {0.35, 0.2}, 0.1, 8.0),
      Pointing(Kind::kHover, {0.0, 0.3, 0.2}, 2.0, 9.0),
      MoveSeat(-0.4, 3.0, 12.0),
      Timed(Kind::kRobotWait, 0.5),
      Pointing(Kind::kLookAt, {0.75, 0.0, 0.35}, 0.0, 1.0),
      Weigh("b", 1.0),
  };
  ExpectRoundTrip(scene);
}

TEST(SceneFileTest, RoundTripsAScriptWithOneActorOnly) {
  Scene scene = OneBlockScene();
  scene.actions = {Weigh("a"), Pointing(Kind::kLookAt, Eigen::Vector3d::Zero(), 0.0, 3.0)};
  ExpectRoundTrip(scene);
}

TEST(SceneFileTest, RoundTripsALightThatCastsSoftShadowsAndHighlights) {
  Scene scene = OneBlockScene();
  scene.light.toward_light_W = {-0.5, 0.2, 1.0};
  scene.light.ambient = 0.25;
  scene.light.casts_shadows = true;
  scene.light.softness = 0.06;
  scene.light.specular = 0.4;
  scene.light.shininess = 250.0;
  const auto read = ParseScene(SceneToJson(scene));
  ASSERT_TRUE(read.has_value()) << read.error().field << ": " << read.error().reason;
  EXPECT_EQ(read->light, scene.light);
  // A file that gives only some of the light's fields keeps the room's light for the rest.
  const auto partial = ParseScene(R"({"light": {"shadows": false}, "objects": []})");
  ASSERT_TRUE(partial.has_value()) << partial.error().reason;
  render::Light expected = RoomLight();
  expected.casts_shadows = false;
  EXPECT_EQ(partial->light, expected);
}

TEST(SceneFileTest, RoundTripsLightChangesAndACameraThatDrifts) {
  Scene scene = OneBlockScene();
  render::Light lamp = scene.light;
  lamp.tint = {1.0, 0.9, 0.8};
  lamp.toward_light_W = {-0.3, -0.2, 1.0};
  scene.light_changes = {{2.0, lamp}};
  scene.camera_drift = CameraDrift{.exposure = 0.15, .white_balance = 0.05, .period = 12.0};
  const auto read = ParseScene(SceneToJson(scene));
  ASSERT_TRUE(read.has_value()) << read.error().field << ": " << read.error().reason;
  EXPECT_EQ(read->light_changes, scene.light_changes);
  EXPECT_EQ(read->camera_drift, scene.camera_drift);
  // A change gives only what changes: the rest is the light before it.
  const auto partial = ParseScene(R"({"light": {"ambient": 0.2}, "light_changes": [{"at": 1, "colour": [1, 0.9, 0.8]},
                                     {"at": 2, "shadows": false}], "objects": []})");
  ASSERT_TRUE(partial.has_value()) << partial.error().field << ": " << partial.error().reason;
  ASSERT_EQ(partial->light_changes.size(), 2u);
  render::Light expected = RoomLight();
  expected.ambient = 0.2;
  expected.tint = {1.0, 0.9, 0.8};
  EXPECT_EQ(partial->light_changes[0].light, expected);
  expected.casts_shadows = false;
  EXPECT_EQ(partial->light_changes[1].light, expected);
  EXPECT_EQ(partial->light_changes[1].at, 2.0);
}

TEST(SceneFileTest, WritesColourNamesCubesAsOneNumberAndLeavesDefaultsOut) {
  Scene scene = OneBlockScene();
  scene.objects.push_back(
      Object("bar", PlantShape::kBlock, {0.04, 0.2, 0.03}, TrueColour{"", {1, 2, 3}}, 0.3, {0.2, -0.3}));
  scene.actions = {Moving(Kind::kDrag, "a", {0.2, 0.0}, 0.15)};
  const std::string json = SceneToJson(scene);
  EXPECT_NE(json.find(R"("color": "blue")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("size": 0.05)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("size": [)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("color": [)"), std::string::npos) << json;
  EXPECT_EQ(json.find("velocity"), std::string::npos) << json;
  EXPECT_EQ(json.find("\"at\""), std::string::npos) << json;
  EXPECT_EQ(json.find("speed"), std::string::npos) << json;
  EXPECT_EQ(json.find("description"), std::string::npos) << json;
  EXPECT_EQ(json.find("light"), std::string::npos) << json;
}

}  // namespace
}  // namespace simrip
