// SimRip — tests of the JSON shapes built from query views.
#include "server/json_views.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/json_body.hpp"

namespace simrip {
namespace {

ObjectView Ball() {
  ObjectView view;
  view.id = 7;
  view.properties.shape = Shape::kBall;
  view.properties.radius = 0.025;
  view.properties.color = {"green", {0, 200, 10}};
  view.properties.mass = 0.08;
  view.position = {0.1, -0.2, 0.025};
  view.velocity = {0.0, 0.5, 0.0};
  view.status = ObjectStatus::kOccluded;
  view.last_seen = 4.25;
  return view;
}

TEST(JsonViewsTest, ObjectHasEveryApiField) {
  const nlohmann::json color = {{"name", "green"}, {"rgb", {0, 200, 10}}};
  EXPECT_EQ(ObjectJson(Ball()), (nlohmann::json{{"id", "o7"},
                                                {"shape", "ball"},
                                                {"color", color},
                                                {"size", {{"radius", 0.025}}},
                                                {"mass", 0.08},
                                                {"position", {0.1, -0.2, 0.025}},
                                                {"velocity", {0.0, 0.5, 0.0}},
                                                {"status", "occluded"},
                                                {"last_seen", 4.25},
                                                {"weight", nullptr}}));
}

TEST(JsonViewsTest, AWeighedObjectSaysItsWeightAndWhetherThatIsHeavy) {
  ObjectView weighed = Ball();
  weighed.weight = 0.2;
  EXPECT_EQ(ObjectJson(weighed)["weight"], (nlohmann::json{{"value", 0.2}, {"category", "heavy"}}));
  weighed.weight = 0.149;  // just under the 0.15 kg line
  EXPECT_EQ(ObjectJson(weighed)["weight"], (nlohmann::json{{"value", 0.149}, {"category", "light"}}));
}

TEST(JsonViewsTest, RgbIsNumbersNotCharacters) {
  const nlohmann::json rgb = ObjectJson(Ball())["color"]["rgb"];
  ASSERT_TRUE(rgb.is_array());
  for (const auto& channel : rgb) EXPECT_TRUE(channel.is_number_unsigned());
  EXPECT_EQ(rgb.dump(), "[0,200,10]");
}

TEST(JsonViewsTest, BlockSizeIsItsEdgeLengths) {
  ObjectView block = Ball();
  block.properties.shape = Shape::kBlock;
  block.properties.size = {0.1, 0.2, 0.3};
  block.status = ObjectStatus::kGone;
  const nlohmann::json json = ObjectJson(block);
  EXPECT_EQ(json["shape"], "block");
  EXPECT_EQ(json["size"], (nlohmann::json{{"x", 0.1}, {"y", 0.2}, {"z", 0.3}}));
  EXPECT_EQ(json["status"], "gone");
}

TEST(JsonViewsTest, WorldCarriesRobotFloatsAsTheirShortestDecimals) {
  WorldView world;
  world.tick = 1234;
  world.t = 12.34;
  world.objects = {Ball()};
  RobotView robot;
  robot.reading.joints = {0.1f, -1.3f, 0.0f, 3.14159f, 0.5f, 0.25f, 2.0f};
  robot.reading.forces = {0.01f, 0, 0, 0, 0, 0, 0};
  robot.reading.gripper = 0.7f;
  world.robot = robot;
  const nlohmann::json json = WorldJson(world);
  EXPECT_EQ(json["tick"], 1234);
  EXPECT_EQ(json["t"], 12.34);
  EXPECT_EQ(json["objects"].size(), 1u);
  EXPECT_EQ(json["robot"]["joints"].dump(), "[0.1,-1.3,0.0,3.14159,0.5,0.25,2.0]");
  EXPECT_EQ(json["robot"]["forces"][0].dump(), "0.01");
  EXPECT_EQ(json["robot"]["gripper"].dump(), "0.7");
  EXPECT_EQ(json["robot"]["head_pose"]["quaternion"], (nlohmann::json{1.0, 0.0, 0.0, 0.0}));
  EXPECT_TRUE(json["robot"]["holding"].is_null());
  EXPECT_TRUE(json["user"].is_null());
  world.robot->holding = 3;
  EXPECT_EQ(WorldJson(world)["robot"]["holding"], "o3");
}

TEST(JsonViewsTest, ObjectsHasNoRobotOrUser) {
  WorldView world;
  world.objects = {Ball(), Ball()};
  const nlohmann::json json = ObjectsJson(world);
  EXPECT_EQ(json.size(), 3u);
  EXPECT_EQ(json["objects"].size(), 2u);
  EXPECT_TRUE(ObjectsJson(WorldView{})["objects"].is_array());
}

TEST(JsonViewsTest, ObjectAtTimeAddsTimeAndTick) {
  const nlohmann::json json = ObjectAtTimeJson(ObjectAtTime{500, 5.0, Ball()});
  EXPECT_EQ(json["t"], 5.0);
  EXPECT_EQ(json["tick"], 500);
  EXPECT_EQ(json["id"], "o7");
  EXPECT_EQ(json.size(), 12u);
}

TEST(JsonViewsTest, TrackListsSamples) {
  const nlohmann::json json =
      TrackJson(3, {{10, 0.1, {1, 2, 3}, ObjectStatus::kVisible},
                    {20, 0.2, {1, 2, 4}, ObjectStatus::kOutOfView}});
  EXPECT_EQ(json["id"], "o3");
  ASSERT_EQ(json["samples"].size(), 2u);
  EXPECT_EQ(json["samples"][1], (nlohmann::json{{"t", 0.2},
                                                {"tick", 20},
                                                {"position", {1.0, 2.0, 4.0}},
                                                {"status", "out_of_view"}}));
  EXPECT_TRUE(TrackJson(3, {})["samples"].is_array());
}

TEST(JsonViewsTest, EpisodeKeepsLargeSeedsExact) {
  EpisodeInfo info;
  info.seed = 18446744073709551615ull;
  EXPECT_EQ(EpisodeJson(info)["seed"].dump(), "18446744073709551615");
}

TEST(JsonViewsTest, EpisodeNamesItsSceneFileOrNull) {
  EpisodeInfo info;
  info.finished = true;
  EXPECT_TRUE(EpisodeJson(info)["scene_file"].is_null());
  EXPECT_EQ(EpisodeJson(info)["finished"], true);
  info.scene_file = "two_blues.json";
  EXPECT_EQ(EpisodeJson(info)["scene_file"], "two_blues.json");
}

TEST(JsonViewsTest, HealthIsOkWithEpisodeAndRange) {
  EpisodeStatus info;
  info.id = "e1";
  info.t_latest = 3.5;
  info.recording = false;
  EXPECT_EQ(HealthJson(info), (nlohmann::json{{"status", "ok"},
                                              {"episode", "e1"},
                                              {"t_latest", 3.5},
                                              {"recording", false}}));
}

TEST(JsonBodyTest, ColourNamesWithInvalidUtf8DoNotThrow) {
  ObjectView ball = Ball();
  ball.properties.color.name = "bl\xC3ue";
  const Response response = JsonResponse(200, ObjectJson(ball));
  EXPECT_EQ(response.status, 200);
  EXPECT_EQ(nlohmann::json::parse(response.body)["color"]["name"], "bl\xEF\xBF\xBDue");
}

}  // namespace
}  // namespace simrip
