// SimRip — checking scenes built in code: what a file cannot even express is refused too.
#include "plant/scenarios/scene_file.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

#include "tests/plant/scene_samples.hpp"

namespace simrip {
namespace {

using namespace scene_testing;  // NOLINT: the shared scenes of these tests

TEST(SceneFileTest, ValidatesAGoodSceneBuiltInCode) { EXPECT_FALSE(ValidateScene(OneBlockScene())); }

TEST(SceneFileTest, ValidateRefusesNonFiniteNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Scene scene = OneBlockScene();
  scene.objects[0].mass = nan;
  ExpectError(ValidateScene(scene), "objects[0].mass", "must be a finite number");
  scene = OneBlockScene();
  scene.look_at.y() = inf;
  ExpectError(ValidateScene(scene), "robot.look_at", "must be finite numbers");
  scene = OneBlockScene();
  scene.seconds = inf;
  ExpectError(ValidateScene(scene), "seconds", "must be a finite number");
  scene = OneBlockScene();
  scene.objects[0].position.x() = nan;
  ExpectError(ValidateScene(scene), "objects[0].position", "must be finite numbers");
  scene = OneBlockScene();
  scene.actions = {Pointing(Kind::kHover, {0.0, nan, 0.2}, 1.0)};
  ExpectError(ValidateScene(scene), "script.user[0].point", "must be finite numbers");
}

TEST(SceneFileTest, ValidateRefusesABallOfUnequalSize) {
  Scene scene = OneBlockScene();
  scene.objects[0].shape = PlantShape::kBall;
  scene.objects[0].size = {0.05, 0.05, 0.06};
  ExpectError(ValidateScene(scene), "objects[0].size", "diameter three times over");
}

TEST(SceneFileTest, ValidateRefusesAColourNameThatIsNotAToken) {
  Scene scene = OneBlockScene();
  scene.objects[0].colour = {"pink", {255, 190, 200}};
  ExpectError(ValidateScene(scene), "objects[0].color", "unknown colour 'pink'");
  scene.objects[0].colour = {"blue", {1, 2, 3}};
  ExpectError(ValidateScene(scene), "objects[0].color", "not that token colour's");
}

TEST(SceneFileTest, ValidateRefusesAnEmptyObjectName) {
  Scene scene = OneBlockScene();
  scene.objects[0].name.clear();
  ExpectError(ValidateScene(scene), "objects[0].name", "is empty");
}

TEST(SceneFileTest, ValidateRefusesAPushAboveTheTable) {
  Scene scene = OneBlockScene();
  scene.actions = {Moving(Kind::kPush, "a", {0.1, 0.0}, 0.35)};
  scene.actions[0].point.z() = 0.2;
  ExpectError(ValidateScene(scene), "script.user[0].to", "must lie on the table top (z = 0)");
}

TEST(SceneFileTest, ValidateCountsEachActorsActionsApart) {
  Scene scene = OneBlockScene();
  scene.actions = {Timed(Kind::kRobotWait, 1.0), Timed(Kind::kUserWait, 1.0), Weigh("nothing")};
  ExpectError(ValidateScene(scene), "script.robot[1].object", "no object is named 'nothing'");
}

TEST(SceneFileTest, ValidateRefusesAWeighingTheArmCannotGraspFromAbove) {
  Scene scene = OneBlockScene();
  scene.objects.push_back(BlueBlock("far", 0.40, 0.40));
  scene.actions = {Weigh("a"), Weigh("far")};
  ExpectError(ValidateScene(scene), "script.robot[1].object", "cannot grasp 'far' from above where it starts, at [0.4, 0.4] (out of reach: ");
  // Anywhere in the workspace is grasped, and on the table nothing is too near the post.
  scene.objects = {BlueBlock("a", kWorkspaceXMax, kWorkspaceHalfY), BlueBlock("b", kWorkspaceXMin, -kWorkspaceHalfY),
                   BlueBlock("c", -0.42, 0.0)};
  scene.actions = {Weigh("a"), Weigh("b"), Weigh("c")};
  EXPECT_FALSE(ValidateScene(scene));
}

}  // namespace
}  // namespace simrip
