// SimRip — reading scene files: every field read with its defaults, and each bad field refused
// with its JSON path and a reason.
#include "plant/scenarios/scene_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/plant/scene_samples.hpp"

namespace simrip {
namespace {

using namespace scene_testing;  // NOLINT: the shared scenes of these tests

TEST(SceneFileTest, ParsesEveryFieldOfAFullScene) {
  const Scene scene = Parsed(R"({
    "name": "full",
    "description": "every field",
    "seconds": 20,
    "user": {"seat": 0.1},
    "robot": {"look_at": [0.1, -0.2, 0.05]},
    "objects": [
      {"name": "heavy blue", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.2, "position": [-0.15, 0.12]},
      {"name": "bar", "shape": "block", "size": [0.04, 0.2, 0.03], "color": [1, 2, 255], "mass": 0.3,
       "position": [0.1, -0.3]},
      {"name": "rolling", "shape": "ball", "size": 0.06, "colour": "red", "mass": 0.05, "position": [0.2, 0.3],
       "velocity": [-0.5, 0.25, 0]}
    ],
    "script": {
      "user": [
        {"action": "wait", "seconds": 1.5},
        {"action": "push", "object": "rolling", "to": [0.05, 0.3], "at": 2},
        {"action": "drag", "object": "heavy blue", "to": [0.2, 0.12], "speed": 0.1, "at": 4},
        {"action": "hover", "point": [0, 0.3, 0.2], "seconds": 2, "at": 9, "amid_commands": true},
        {"action": "move_seat", "seat": -0.4, "seconds": 3, "at": 12}
      ],
      "robot": [
        {"action": "wait", "seconds": 0.5},
        {"action": "look_at", "point": [0.75, 0, 0.35], "at": 1},
        {"action": "weigh", "object": "heavy blue", "at": 1}
      ]
    }
  })");
  EXPECT_EQ(scene.name, "full");
  EXPECT_EQ(scene.description, "every field");
  EXPECT_EQ(scene.seconds, 20.0);
  EXPECT_EQ(scene.seat, 0.1);
  EXPECT_EQ(scene.look_at, Eigen::Vector3d(0.1, -0.2, 0.05));
  ASSERT_EQ(scene.objects.size(), 3u);

  const SceneObject& blue = scene.objects[0];
  EXPECT_EQ(blue.name, "heavy blue");
  EXPECT_EQ(blue.shape, PlantShape::kBlock);
  EXPECT_EQ(blue.size, Eigen::Vector3d::Constant(0.05));
  EXPECT_EQ(blue.colour.name, "blue");
  EXPECT_EQ(blue.colour.rgb, TokenColour("blue").rgb);
  EXPECT_EQ(blue.mass, 0.2);
  EXPECT_EQ(blue.position, Eigen::Vector2d(-0.15, 0.12));
  EXPECT_EQ(blue.velocity, Eigen::Vector3d::Zero());

  const SceneObject& bar = scene.objects[1];
  EXPECT_EQ(bar.size, Eigen::Vector3d(0.04, 0.2, 0.03));
  EXPECT_EQ(bar.colour.name, "");
  EXPECT_EQ(bar.colour.rgb, (std::array<std::uint8_t, 3>{1, 2, 255}));

  const SceneObject& ball = scene.objects[2];
  EXPECT_EQ(ball.shape, PlantShape::kBall);
  EXPECT_EQ(ball.size, Eigen::Vector3d::Constant(0.06));
  EXPECT_EQ(ball.colour.name, "red");
  EXPECT_EQ(ball.colour.rgb, TokenColour("red").rgb);
  EXPECT_EQ(ball.velocity, Eigen::Vector3d(-0.5, 0.25, 0.0));

  ASSERT_EQ(scene.actions.size(), 8u);
  const std::vector<SceneAction>& a = scene.actions;
  EXPECT_EQ(a[0].kind, Kind::kUserWait);
  EXPECT_EQ(a[0].seconds, 1.5);
  EXPECT_EQ(a[0].at, 0.0);
  EXPECT_EQ(a[1].kind, Kind::kPush);
  EXPECT_EQ(a[1].object, "rolling");
  EXPECT_EQ(a[1].point, Eigen::Vector3d(0.05, 0.3, 0.0));
  EXPECT_EQ(a[1].speed, 0.35);
  EXPECT_EQ(a[1].at, 2.0);
  EXPECT_EQ(a[2].kind, Kind::kDrag);
  EXPECT_EQ(a[2].object, "heavy blue");
  EXPECT_EQ(a[2].point, Eigen::Vector3d(0.2, 0.12, 0.0));
  EXPECT_EQ(a[2].speed, 0.1);
  EXPECT_EQ(a[3].kind, Kind::kHover);
  EXPECT_EQ(a[3].point, Eigen::Vector3d(0.0, 0.3, 0.2));
  EXPECT_EQ(a[3].seconds, 2.0);
  EXPECT_EQ(a[3].at, 9.0);
  EXPECT_TRUE(a[3].amid_commands);
  EXPECT_FALSE(a[2].amid_commands) << "unless the file says so, an action holds the clock";
  EXPECT_EQ(a[4].kind, Kind::kMoveSeat);
  EXPECT_EQ(a[4].seat, -0.4);
  EXPECT_EQ(a[4].seconds, 3.0);
  EXPECT_EQ(a[5].kind, Kind::kRobotWait);
  EXPECT_EQ(a[5].seconds, 0.5);
  EXPECT_EQ(a[6].kind, Kind::kLookAt);
  EXPECT_EQ(a[6].point, Eigen::Vector3d(0.75, 0.0, 0.35));
  EXPECT_EQ(a[6].at, 1.0);
  EXPECT_EQ(a[7].kind, Kind::kWeigh);
  EXPECT_EQ(a[7].object, "heavy blue");
}

TEST(SceneFileTest, DefaultsWhatTheFileLeavesOut) {
  const std::expected<Scene, SceneError> scene = ParseScene(R"({
    "objects": [{"name": "a", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0, 0]}],
    "script": {"user": [{"action": "drag", "object": "a", "to": [0.2, 0]}]}
  })", "from_stem");
  ASSERT_TRUE(scene) << scene.error().message();
  EXPECT_EQ(scene->name, "from_stem");
  EXPECT_EQ(scene->description, "");
  EXPECT_EQ(scene->seconds, 10.0);
  EXPECT_EQ(scene->seat, 0.0);
  EXPECT_EQ(scene->look_at, Eigen::Vector3d::Zero());
  ASSERT_EQ(scene->actions.size(), 1u);
  EXPECT_EQ(scene->actions[0].speed, 0.15);
  EXPECT_EQ(scene->actions[0].at, 0.0);
}

TEST(SceneFileTest, AnEmptyTableIsAScene) {
  const Scene scene = Parsed(R"({"objects": []})");
  EXPECT_EQ(scene.name, "scene");
  EXPECT_TRUE(scene.objects.empty());
  EXPECT_TRUE(scene.actions.empty());
}

TEST(SceneFileTest, AnUnnamedObjectIsCalledByItsColourAndShape) {
  const Scene scene = Parsed(R"({"objects": [
    {"shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0, 0]},
    {"name": "", "shape": "ball", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0.2, 0]},
    {"shape": "block", "size": 0.05, "color": "green", "mass": 0.1, "position": [-0.2, 0]}
  ]})");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].name, "blue block");
  EXPECT_EQ(scene.objects[1].name, "blue ball");
  EXPECT_EQ(scene.objects[2].name, "green block");
}

TEST(SceneFileTest, TouchingObjectsDoNotOverlap) {
  // Edge to edge, and a ball beside a block's corner whose bounding squares overlap.
  Parsed(R"({"objects": [
    {"name": "a", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0, 0]},
    {"name": "b", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0.05, 0]},
    {"name": "c", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1, "position": [-0.0475, 0.0475]}
  ]})");
}

// ---------------------------------------------------------------------------------------
// Writing

TEST(SceneFileTest, AnActionWithoutAtStartsWithThePreviousOneOfItsList) {
  const auto scene = ParseScene(WithScript(R"("user": [{"action": "wait", "seconds": 1, "at": 3}, {"action": "wait", "seconds": 2}],
                                              "robot": [{"action": "weigh", "object": "a"}])"));
  ASSERT_TRUE(scene.has_value()) << scene.error().message();
  ASSERT_EQ(scene->actions.size(), 3u);
  EXPECT_EQ(scene->actions[1].at, 3.0) << "queued straight after the wait at 3 s";
  EXPECT_EQ(scene->actions[2].at, 0.0) << "the robot's list starts at 0, whatever the user's does";
  const nlohmann::json written = nlohmann::json::parse(SceneToJson(*scene));
  EXPECT_EQ(written["script"]["user"][0]["at"], 3.0);
  EXPECT_FALSE(written["script"]["user"][1].contains("at")) << written.dump();
  EXPECT_EQ(ParseScene(SceneToJson(*scene))->actions, scene->actions);
}

// ---------------------------------------------------------------------------------------
// Refusing bad files: each case a scene file with one fault, the field and a piece of the reason.

struct BadFile {
  std::string label;
  std::string json;
  std::string field;
  std::string reason_part;
};

void PrintTo(const BadFile& file, std::ostream* out) { *out << file.label; }

const std::vector<BadFile>& BadFiles() {
  static const std::vector<BadFile> kFiles{
      // The file as a whole.
      {"syntax_error", "{\n  \"seconds\": 10,\n  \"objects\": [,]\n}", "", "line 3, column 15"},
      {"syntax_error_first_line", R"({"objects": [] oops})", "", "line 1, column 16"},
      {"empty_text", "", "", "line 1, column 1"},
      {"root_not_object", "[1, 2]", "", "one JSON object"},
      {"duplicate_key", R"({"seconds": 1, "seconds": 2, "objects": []})", "", "'seconds' appears twice"},
      {"number_overflow", WithRoot(R"("seconds": 1e999)"), "", "out of range"},
      // Unknown fields.
      {"unknown_root_field", WithRoot(R"("sconds": 10)"), "sconds", "unknown field 'sconds'; a scene takes name, "},
      {"unknown_object_field",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "colr": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].colr", "unknown field 'colr'; an object takes name, shape, size, color, colour, mass"},
      {"unknown_user_field", WithRoot(R"("user": {"sit": 0.1})"), "user.sit", "unknown field 'sit'"},
      {"unknown_robot_field", WithRoot(R"("robot": {"look": [0, 0, 0]})"), "robot.look", "takes look_at"},
      {"unknown_script_field", WithScript(R"("users": [])"), "script.users", "the script takes user, robot"},
      {"unknown_action_field", WithScript(R"("user": [{"action": "push", "object": "a", "to": [0, 0], "seconds": 1}])"),
       "script.user[0].seconds", "\"push\" takes action, at, object, to, speed"},
      // Missing fields.
      {"missing_objects", R"({"seconds": 5})", "objects", "missing"},
      {"missing_shape", WithObject(R"({"name": "a", "size": 0.05, "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].shape", "missing; give \"block\" or \"ball\""},
      {"missing_size", WithObject(R"({"name": "a", "shape": "ball", "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].size", "missing"},
      {"missing_colour", WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "mass": 0.1, "position": [0, 0]})"),
       "objects[0].color", "missing; give a colour name"},
      {"missing_mass", WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "position": [0, 0]})"),
       "objects[0].mass", "missing; give the mass in kilograms"},
      {"missing_position", WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1})"),
       "objects[0].position", "missing"},
      {"missing_action", WithScript(R"("user": [{"seconds": 1}])"), "script.user[0].action", "missing"},
      {"missing_wait_seconds", WithScript(R"("robot": [{"action": "wait"}])"), "script.robot[0].seconds", "missing"},
      {"missing_push_to", WithScript(R"("user": [{"action": "push", "object": "a"}])"), "script.user[0].to", "missing"},
      {"missing_push_object", WithScript(R"("user": [{"action": "push", "to": [0, 0]}])"), "script.user[0].object",
       "missing"},
      {"missing_hover_point", WithScript(R"("user": [{"action": "hover", "seconds": 1}])"), "script.user[0].point",
       "missing"},
      {"missing_seat", WithScript(R"("user": [{"action": "move_seat", "seconds": 1}])"), "script.user[0].seat",
       "missing"},
      {"missing_weigh_object", WithScript(R"("robot": [{"action": "weigh"}])"), "script.robot[0].object", "missing"},
      // Wrong types and lengths.
      {"mass_a_string",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": "heavy", "position": [0, 0]})"),
       "objects[0].mass", "must be a number; got a string \"heavy\""},
      {"name_a_number", WithRoot(R"("name": 7)"), "name", "must be a string; got the number 7"},
      {"seconds_a_boolean", WithRoot(R"("seconds": true)"), "seconds", "must be a number; got the boolean true"},
      {"seat_null", WithRoot(R"("user": {"seat": null})"), "user.seat", "must be a number; got null"},
      {"objects_not_array", R"({"objects": {"a": 1}})", "objects", "must be an array of objects"},
      {"object_not_object", R"({"objects": [3]})", "objects[0]", "must be an object"},
      {"user_not_object", WithRoot(R"("user": 0.1)"), "user", "must be an object"},
      {"script_not_object", WithRoot(R"("script": [])"), "script", "must be an object"},
      {"actor_list_not_array", WithScript(R"("user": {"action": "wait"})"), "script.user", "must be an array"},
      {"action_not_object", WithScript(R"("robot": ["wait"])"), "script.robot[0]", "must be an action"},
      {"position_too_short",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1, "position": [0.1]})"),
       "objects[0].position", "must be [x, y] (2 numbers); got an array [0.1]"},
      {"position_element_string",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1, "position": [0, "a"]})"),
       "objects[0].position[1]", "must be a number"},
      {"velocity_too_long",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1, "position": [0, 0],
                      "velocity": [1, 0, 0, 0]})"),
       "objects[0].velocity", "must be [vx, vy, vz] (3 numbers)"},
      {"look_at_too_short", WithRoot(R"("robot": {"look_at": [0, 0]})"), "robot.look_at", "must be [x, y, z]"},
      {"hover_point_too_short", WithScript(R"("user": [{"action": "hover", "point": [0, 0], "seconds": 1}])"),
       "script.user[0].point", "must be [x, y, z]"},
      {"push_to_too_long", WithScript(R"("user": [{"action": "push", "object": "a", "to": [0, 0, 0]}])"),
       "script.user[0].to", "must be [x, y]"},
      {"block_size_too_short",
       WithObject(R"({"name": "a", "shape": "block", "size": [0.05, 0.05], "color": "red", "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].size", "must be [sx, sy, sz]"},
      {"size_a_string",
       WithObject(R"({"name": "a", "shape": "block", "size": "big", "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].size", "must be a number (metres) or, for a block, [sx, sy, sz]"},
      {"ball_size_array",
       WithObject(R"({"name": "a", "shape": "ball", "size": [0.05, 0.05, 0.05], "color": "red", "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].size", "a ball's size is one number, its diameter"},
      // Shapes and colours.
      {"unknown_shape",
       WithObject(R"({"name": "a", "shape": "cube", "size": 0.05, "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].shape", "unknown shape 'cube'; use \"block\" or \"ball\""},
      {"unknown_colour",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "pink", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].color", "unknown colour 'pink'; use red, green, blue, yellow, purple or [r, g, b]"},
      {"unknown_colour_spelt_colour",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "colour": "Blue", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].colour", "unknown colour 'Blue'"},
      {"color_and_colour",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "colour": "red", "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].colour", "synonyms, keep one"},
      {"colour_a_number",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": 3, "mass": 0.1, "position": [0, 0]})"),
       "objects[0].color", "must be a colour name or [r, g, b]"},
      {"rgb_too_short",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": [1, 2], "mass": 0.1, "position": [0, 0]})"),
       "objects[0].color", "must be [r, g, b] (3 whole numbers 0..255)"},
      {"rgb_above_255",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": [0, 300, 0], "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].color", "component g is the number 300; r, g and b are whole numbers 0..255"},
      {"rgb_negative",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": [0, 0, -1], "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].color", "component b is the number -1"},
      {"rgb_fraction",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": [12.5, 0, 0], "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].color", "component r is the number 12.5"},
      {"rgb_string",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": ["ff", 0, 0], "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].color", "component r is a string \"ff\""},
      // Names.
      {"unnamed_rgb_object",
       AfterBlockA(R"({"shape": "ball", "size": 0.05, "color": [9, 9, 9], "mass": 0.1, "position": [0.2, 0]})"),
       "objects[1].name", "an object with an [r, g, b] colour needs a name"},
      {"unnamed_default_taken",
       AfterBlockA(R"({"shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0.2, 0],
                       "name": "blue block"}, {"shape": "block", "size": 0.05, "color": "blue", "mass": 0.1,
                       "position": [-0.2, 0]})"),
       "objects[2].name", "the default name 'blue block' would also be the name of objects[1]"},
      {"duplicate_name", AfterBlockA(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1,
                                         "position": [0.2, 0]})"),
       "objects[1].name", "'a' is also the name of objects[0]; give each object its own name"},
      {"empty_scene_name", WithRoot(R"("name": "")"), "name", "is empty"},
      {"long_scene_name", WithRoot(Cat({R"("name": ")", std::string(101, 'n'), "\""})), "name",
       "longer than 100 bytes"},
      // A name quoted in a reason is cut between characters, not inside one ('→' is 3 bytes).
      {"long_name_cut_between_characters", WithRoot(Cat({R"("name": ")", Repeated("→", 40), "\""})), "name",
       Cat({"'", Repeated("→", 13), "…' is longer than 100 bytes"})},
      {"long_description", WithRoot(Cat({R"("description": ")", std::string(501, 'd'), "\""})), "description",
       "longer than 500 bytes"},
      {"description_two_lines", WithRoot(R"("description": "one\ntwo")"), "description", "line break"},
      // Scene-wide ranges.
      {"seconds_zero", WithRoot(R"("seconds": 0)"), "seconds", "give more than 0 and at most 100000 seconds"},
      {"seconds_too_many", WithRoot(R"("seconds": 100001)"), "seconds", "at most 100000"},
      {"seat_too_far", WithRoot(R"("user": {"seat": 0.7})"), "user.seat", "|y| ≤ 0.6"},
      {"look_at_outside_box", WithRoot(R"("robot": {"look_at": [2, 0, 0]})"), "robot.look_at",
       "(2, 0, 0) is outside |x| ≤ 1.5, |y| ≤ 1.5, 0 ≤ z ≤ 1.5 m"},
      {"look_at_below_table", WithRoot(R"("robot": {"look_at": [0, 0, -0.1]})"), "robot.look_at", "is outside"},
      // Objects' sizes, masses, speeds.
      {"size_too_small",
       WithObject(R"({"name": "a", "shape": "block", "size": 0.005, "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].size", "edge 0.005 m is outside 0.01..0.2 m"},
      {"block_edge_too_long",
       WithObject(R"({"name": "a", "shape": "block", "size": [0.05, 0.3, 0.05], "color": "red", "mass": 0.1,
                      "position": [0, 0]})"),
       "objects[0].size", "edge 0.3 m"},
      {"ball_too_big",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.25, "color": "red", "mass": 0.1, "position": [0, 0]})"),
       "objects[0].size", "diameter 0.25 m is outside"},
      {"negative_mass",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": -0.2, "position": [0, 0]})"),
       "objects[0].mass", "is negative (-0.2 kg)"},
      {"zero_mass",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0, "position": [0, 0]})"),
       "objects[0].mass", "is zero"},
      {"mass_too_large",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 6, "position": [0, 0]})"),
       "objects[0].mass", "6 kg is more than 5 kg"},
      {"launch_too_fast",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.05, "color": "red", "mass": 0.1, "position": [0, 0],
                      "velocity": [3, 4, 0.1]})"),
       "objects[0].velocity", "is more than 5 m/s"},
      // On the table, apart.
      {"block_off_far_edge",
       WithObject(R"({"name": "a", "shape": "block", "size": 0.05, "color": "red", "mass": 0.1, "position": [0.44, 0]})"),
       "objects[0].position", "'a' reaches past the table's edge (it covers x 0.415..0.465"},
      {"ball_off_left_edge",
       WithObject(R"({"name": "a", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1, "position": [0, 0.58]})"),
       "objects[0].position", "reaches past the table's edge"},
      {"bar_off_near_edge",
       WithObject(R"({"name": "a", "shape": "block", "size": [0.2, 0.02, 0.02], "color": "red", "mass": 0.1,
                      "position": [-0.4, 0]})"),
       "objects[0].position", "move it inward"},
      {"blocks_overlap",
       AfterBlockA(R"({"name": "blue block", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.1,
                       "position": [0.04, 0.04]})"),
       "objects[1].position", "objects[1] ('blue block') overlaps objects[0] ('a'); move them apart"},
      {"balls_overlap",
       R"({"objects": [{"name": "a", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1, "position": [0, 0]},
                       {"name": "b", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1,
                        "position": [0.04, 0.04]}]})",
       "objects[1].position", "objects[1] ('b') overlaps objects[0] ('a')"},
      {"ball_overlaps_block_side",
       AfterBlockA(R"({"name": "red ball", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1,
                       "position": [0.05, 0.01]})"),
       "objects[1].position", "objects[1] ('red ball') overlaps objects[0] ('a')"},
      {"ball_overlaps_block_corner",
       AfterBlockA(R"({"name": "red ball", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.1,
                       "position": [-0.045, 0.045]})"),
       "objects[1].position", "overlaps objects[0]"},
      // The script.
      {"unknown_user_action", WithScript(R"("user": [{"action": "pull"}])"), "script.user[0].action",
       "unknown action 'pull'; the user's actions are wait, push, drag, hover, move_seat"},
      {"user_action_for_robot", WithScript(R"("robot": [{"action": "push", "object": "a", "to": [0, 0]}])"),
       "script.robot[0].action", "the robot's actions are wait, look_at, weigh"},
      {"push_unknown_object", WithScript(R"("user": [{"action": "push", "object": "ghost", "to": [0, 0]}])"),
       "script.user[0].object", "no object is named 'ghost'; the scene's objects are 'a', 'b'"},
      {"weigh_unknown_object", WithScript(R"("robot": [{"action": "weigh", "object": "A"}])"),
       "script.robot[0].object", "no object is named 'A'"},
      {"drag_to_off_table", WithScript(R"("user": [{"action": "drag", "object": "a", "to": [0.5, 0]}])"),
       "script.user[0].to", "[0.5, 0] is off the table"},
      {"push_too_far_off_table", WithScript(R"("user": [{"action": "push", "object": "a", "to": [0, 0.76]}])"),
       "script.user[0].to", "[0, 0.76] is too far off the table; a push ends at most 0.15 m past its edge: give |x| ≤ 0.6, |y| ≤ 0.75"},
      {"amid_commands_not_boolean",
       WithScript(R"("user": [{"action": "push", "object": "a", "to": [0, 0.7], "amid_commands": 1}])"),
       "script.user[0].amid_commands", "must be true or false; got the number 1"},
      {"amid_commands_on_a_wait",
       WithScript(R"("user": [{"action": "wait", "seconds": 1, "amid_commands": true}])"),
       "script.user[0].amid_commands", "unknown field 'amid_commands'"},
      {"at_negative", WithScript(R"("user": [{"action": "wait", "seconds": 1, "at": -1}])"), "script.user[0].at",
       "-1 is negative"},
      {"at_past_the_end", WithScript(R"("robot": [{"action": "weigh", "object": "a", "at": 21}])"),
       "script.robot[0].at", "21 is past the episode's end (20 s)"},
      {"at_decreasing",
       WithScript(R"("user": [{"action": "wait", "seconds": 1, "at": 5}, {"action": "wait", "seconds": 1, "at": 3}])"),
       "script.user[1].at", "3 is before the previous user action's (5)"},
      {"at_decreasing_robot",
       WithScript(R"("user": [{"action": "wait", "seconds": 1, "at": 9}],
                     "robot": [{"action": "wait", "seconds": 1, "at": 4}, {"action": "weigh", "object": "a", "at": 2}])"),
       "script.robot[1].at", "2 is before the previous robot action's (4)"},
      {"wait_zero_seconds", WithScript(R"("user": [{"action": "wait", "seconds": 0}])"), "script.user[0].seconds",
       "give more than 0 and at most 1000 seconds"},
      {"robot_wait_negative", WithScript(R"("robot": [{"action": "wait", "seconds": -2}])"),
       "script.robot[0].seconds", "-2 is not a usable duration"},
      {"hover_too_long", WithScript(R"("user": [{"action": "hover", "point": [0, 0, 0.2], "seconds": 1001}])"),
       "script.user[0].seconds", "at most 1000"},
      {"hover_point_outside_box", WithScript(R"("user": [{"action": "hover", "point": [0, 2, 0.2], "seconds": 1}])"),
       "script.user[0].point", "is outside"},
      {"move_seat_too_far", WithScript(R"("user": [{"action": "move_seat", "seat": -0.65, "seconds": 2}])"),
       "script.user[0].seat", "seat -0.65 m is past the end of the far side"},
      {"move_seat_zero_seconds", WithScript(R"("user": [{"action": "move_seat", "seat": 0.2, "seconds": 0}])"),
       "script.user[0].seconds", "give more than 0"},
      {"push_slanted", WithScript(R"("user": [{"action": "push", "object": "b", "to": [0.05, 0.3]}])"),
       "script.user[0].to", "runs 27° off the table's axes from the object at [-0.15, 0.2]; the hand moves objects reliably only along x or y (within 5°), so give e.g. [0.05, 0.2]"},
      {"drag_slanted", WithScript(R"("user": [{"action": "drag", "object": "a", "to": [0.05, -0.2]}])"),
       "script.user[0].to", "so give e.g. [0, -0.2]"},
      {"drag_nowhere", WithScript(R"("user": [{"action": "drag", "object": "a", "to": [0.005, 0]}])"),
       "script.user[0].to", "is within 0.01 m of the object, which starts at [0, 0]"},
      {"push_speed_zero", WithScript(R"("user": [{"action": "push", "object": "a", "to": [0, 0], "speed": 0}])"),
       "script.user[0].speed", "0 m/s is not a usable hand speed"},
      {"drag_speed_too_fast", WithScript(R"("user": [{"action": "drag", "object": "a", "to": [0, 0], "speed": 2.5}])"),
       "script.user[0].speed", "at most 2 m/s"},
      // The light.
      {"light_not_object", WithRoot(R"("light": [0, 0, 1])"), "light", "must be an object"},
      {"unknown_light_field", WithRoot(R"("light": {"brightness": 2})"), "light.brightness",
       "takes toward, ambient, shadows, softness, specular, shininess, colour"},
      {"light_from_below", WithRoot(R"("light": {"toward": [1, 0, -0.2]})"), "light.toward", "does not point above the table"},
      {"light_at_zero", WithRoot(R"("light": {"toward": [0, 0, 0]})"), "light.toward", "does not point above the table"},
      {"ambient_over_one", WithRoot(R"("light": {"ambient": 1.5})"), "light.ambient", "1.5 is not a share of the light"},
      {"shadows_a_number", WithRoot(R"("light": {"shadows": 1})"), "light.shadows", "must be true or false"},
      {"softness_too_wide", WithRoot(R"("light": {"softness": 0.5})"), "light.softness", "give 0 (hard shadows) to 0.2"},
      {"specular_negative", WithRoot(R"("light": {"specular": -0.1})"), "light.specular", "give 0 (none) to 1"},
      {"shininess_zero", WithRoot(R"("light": {"shininess": 0})"), "light.shininess", "give 1 (broad) to 10000"},
      {"colour_over_white", WithRoot(R"("light": {"colour": [1.2, 1, 1]})"), "light.colour", "give each of red, green and blue 0 to 1"},
      {"changes_not_array", WithRoot(R"("light_changes": {"at": 1})"), "light_changes", "must be an array"},
      {"change_without_at", WithRoot(R"("light_changes": [{"ambient": 0.2}])"), "light_changes[0].at", "missing"},
      {"changes_out_of_order", WithRoot(R"("light_changes": [{"at": 3}, {"at": 2}])"), "light_changes[1].at",
       "list the changes in time order"},
      {"change_past_the_end", WithRoot(R"("seconds": 5, "light_changes": [{"at": 6}])"), "light_changes[0].at",
       "within the episode"},
      {"change_bad_field", WithRoot(R"("light_changes": [{"at": 1, "brightness": 2}])"), "light_changes[0].brightness",
       "unknown field"},
      {"change_bad_light", WithRoot(R"("light_changes": [{"at": 1, "softness": 1}])"), "light_changes[0].softness",
       "give 0 (hard shadows) to 0.2"},
      {"camera_unknown_field", WithRoot(R"("camera": {"iso": 800})"), "camera.iso", "unknown field"},
      {"exposure_drift_too_wide", WithRoot(R"("camera": {"exposure_drift": 0.8})"), "camera.exposure_drift", "give 0 to 0.5"},
      {"drift_period_zero", WithRoot(R"("camera": {"drift_period": 0})"), "camera.drift_period", "give 1 to 3600 s"},
      {"look_at_action_outside_box", WithScript(R"("robot": [{"action": "look_at", "point": [0, 0, 1.6]}])"),
       "script.robot[0].point", "is outside"},
  };
  return kFiles;
}

class SceneFileErrorTest : public testing::TestWithParam<BadFile> {};

TEST_P(SceneFileErrorTest, NamesTheFieldAndTheReason) {
  const BadFile& file = GetParam();
  const std::expected<Scene, SceneError> scene = ParseScene(file.json);
  ASSERT_FALSE(scene) << "accepted:\n" << file.json;
  ExpectError(scene.error(), file.field, file.reason_part);
}

INSTANTIATE_TEST_SUITE_P(SceneFile, SceneFileErrorTest, testing::ValuesIn(BadFiles()),
                         [](const testing::TestParamInfo<BadFile>& info) { return info.param.label; });

TEST(SceneFileTest, RefusesMoreThan64Objects) {
  std::string objects;
  for (int i = 0; i < 65; ++i) {
    objects += Cat({i == 0 ? "" : ", ", R"({"name": "o)", std::to_string(i),
                    R"(", "shape": "ball", "size": 0.02, "color": "red", "mass": 0.1, "position": [0, 0]})"});
  }
  const std::expected<Scene, SceneError> scene = ParseScene(Cat({R"({"objects": [)", objects, "]}"}));
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "objects", "has 65 objects; a scene holds at most 64");
}

TEST(SceneFileTest, RefusesMoreThan256Actions) {
  std::string waits;
  for (int i = 0; i < 257; ++i) waits += Cat({i == 0 ? "" : ", ", R"({"action": "wait", "seconds": 1})"});
  const std::expected<Scene, SceneError> scene = ParseScene(WithScript(Cat({R"("user": [)", waits, "]"})));
  ASSERT_FALSE(scene);
  ExpectError(scene.error(), "script", "has 257 actions; a script holds at most 256");
}

TEST(SceneFileTest, AMessageIsTheFieldThenTheReason) {
  const std::expected<Scene, SceneError> scene = ParseScene(WithRoot(R"("user": {"seat": 0.9})"));
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().message().rfind("user.seat: seat 0.9 m", 0), 0u) << scene.error().message();
  EXPECT_EQ((SceneError{"", "whole file"}).message(), "whole file");
}

// ---------------------------------------------------------------------------------------
// Scenes built in code: what no JSON file can hold, ValidateScene still refuses.

}  // namespace
}  // namespace simrip
