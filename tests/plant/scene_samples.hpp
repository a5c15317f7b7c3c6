// SimRip tests — what the scene-file tests share: scenes in code and in JSON fragments, and
// the checks that compare scenes and errors.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scene_file.hpp"

namespace simrip::scene_testing {

using Kind = SceneAction::Kind;

// Appended part by part: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
inline std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view part : parts) text += part;
  return text;
}

//! Field by field, so a failure names what differs.
inline void ExpectSameScene(const Scene& actual, const Scene& expected) {
  EXPECT_EQ(actual.name, expected.name);
  EXPECT_EQ(actual.description, expected.description);
  EXPECT_EQ(actual.seconds, expected.seconds);
  EXPECT_EQ(actual.seat, expected.seat);
  EXPECT_EQ(actual.look_at, expected.look_at);
  ASSERT_EQ(actual.objects.size(), expected.objects.size());
  for (std::size_t i = 0; i < actual.objects.size(); ++i) {
    const SceneObject& a = actual.objects[i];
    const SceneObject& e = expected.objects[i];
    SCOPED_TRACE(e.name);
    EXPECT_EQ(a.name, e.name);
    EXPECT_EQ(a.shape, e.shape);
    EXPECT_EQ(a.size, e.size);
    EXPECT_EQ(a.colour.name, e.colour.name);
    EXPECT_EQ(a.colour.rgb, e.colour.rgb);
    EXPECT_EQ(a.mass, e.mass);
    EXPECT_EQ(a.position, e.position);
    EXPECT_EQ(a.velocity, e.velocity);
  }
  ASSERT_EQ(actual.actions.size(), expected.actions.size());
  for (std::size_t i = 0; i < actual.actions.size(); ++i) {
    const SceneAction& a = actual.actions[i];
    const SceneAction& e = expected.actions[i];
    SCOPED_TRACE(i);
    EXPECT_EQ(a.kind, e.kind);
    EXPECT_EQ(a.at, e.at);
    EXPECT_EQ(a.seconds, e.seconds);
    EXPECT_EQ(a.object, e.object);
    EXPECT_EQ(a.point, e.point);
    EXPECT_EQ(a.seat, e.seat);
    EXPECT_EQ(a.speed, e.speed);
  }
}

inline Scene Parsed(std::string_view json) {
  const std::expected<Scene, SceneError> scene = ParseScene(json);
  EXPECT_TRUE(scene) << scene.error().message();
  return scene.value_or(Scene{});
}

inline void ExpectRoundTrip(const Scene& scene) {
  const std::optional<SceneError> error = ValidateScene(scene);
  ASSERT_FALSE(error) << error->message();
  const std::string json = SceneToJson(scene);
  const std::expected<Scene, SceneError> again = ParseScene(json);
  ASSERT_TRUE(again) << again.error().message() << "\n" << json;
  ExpectSameScene(*again, scene);
}

inline SceneObject Object(std::string name, PlantShape shape, Eigen::Vector3d size, TrueColour colour, double mass,
                   Eigen::Vector2d position, Eigen::Vector3d velocity = Eigen::Vector3d::Zero()) {
  return {std::move(name), shape, size, std::move(colour), mass, position, velocity};
}

inline SceneObject BlueBlock(std::string name, double x, double y) {
  return Object(std::move(name), PlantShape::kBlock, Eigen::Vector3d::Constant(0.05), TokenColour("blue"), 0.1,
                {x, y});
}

inline SceneAction Action(Kind kind, double at) {
  SceneAction action;
  action.kind = kind;
  action.at = at;
  return action;
}

inline SceneAction Timed(Kind kind, double seconds, double at = 0.0) {
  SceneAction action = Action(kind, at);
  action.seconds = seconds;
  return action;
}

//! A push or a drag.
inline SceneAction Moving(Kind kind, std::string object, Eigen::Vector2d to, double speed, double at = 0.0) {
  SceneAction action = Action(kind, at);
  action.object = std::move(object);
  action.point = {to.x(), to.y(), 0.0};
  action.speed = speed;
  return action;
}

//! A hover (with `seconds`) or a look_at.
inline SceneAction Pointing(Kind kind, Eigen::Vector3d point, double seconds = 0.0, double at = 0.0) {
  SceneAction action = Timed(kind, seconds, at);
  action.point = point;
  return action;
}

inline SceneAction MoveSeat(double seat, double seconds, double at = 0.0) {
  SceneAction action = Timed(Kind::kMoveSeat, seconds, at);
  action.seat = seat;
  return action;
}

inline SceneAction Weigh(std::string object, double at = 0.0) {
  SceneAction action = Action(Kind::kWeigh, at);
  action.object = std::move(object);
  return action;
}

//! A valid scene to spoil one field of.
inline Scene OneBlockScene() {
  Scene scene;
  scene.name = "one block";
  scene.objects.push_back(BlueBlock("a", 0.0, 0.0));
  return scene;
}

inline void ExpectError(const std::optional<SceneError>& error, std::string_view field, std::string_view reason_part) {
  ASSERT_TRUE(error.has_value()) << "no error; expected one at " << field;
  EXPECT_EQ(error->field, field) << error->message();
  EXPECT_NE(error->reason.find(reason_part), std::string::npos) << error->message();
}


// Fragments the cases are built from.
inline constexpr std::string_view kBlockA =
    R"({"name": "a", "shape": "block", "size": 0.05, "color": "blue", "mass": 0.1, "position": [0, 0]})";
inline constexpr std::string_view kBlockB =
    R"({"name": "b", "shape": "block", "size": 0.05, "color": "red", "mass": 0.1, "position": [-0.15, 0.2]})";

inline std::string Repeated(std::string_view text, int times) {
  std::string repeated;
  for (int i = 0; i < times; ++i) repeated += text;
  return repeated;
}

//! A scene of the one object given.
inline std::string WithObject(std::string_view object) { return Cat({R"({"objects": [)", object, "]}"}); }
//! A scene of block a, then the object given.
inline std::string AfterBlockA(std::string_view object) { return Cat({R"({"objects": [)", kBlockA, ", ", object, "]}"}); }
//! Block a and the root fields given.
inline std::string WithRoot(std::string_view fields) { return Cat({"{", fields, R"(, "objects": [)", kBlockA, "]}"}); }
//! 20 seconds, blocks a and b, and the script's fields given.
inline std::string WithScript(std::string_view script) {
  return Cat({R"({"seconds": 20, "objects": [)", kBlockA, ", ", kBlockB, R"(], "script": {)", script, "}}"});
}

}  // namespace simrip::scene_testing
