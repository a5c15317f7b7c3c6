// SimRip — a Scene runs in the plant as it says: the layout, seat and gaze at step 0, each
// script action's effect in the plant's truth, `at` delaying an action, and every built-in
// scenario being the scene it lays out.
#include "plant/scenarios/tabletop_scenarios.hpp"
#include "tabletop/scenario_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plant/scenarios/scene_actions.hpp"
#include "plant/scenarios/scene_file.hpp"
#include "tests/plant/sensor_bytes.hpp"

namespace simrip {
namespace {

constexpr std::uint64_t kSeed = 3;

constexpr const char* kTwoObjects = R"({
  "name": "two on the table",
  "description": "a tall block and a ball rolling away",
  "seconds": 4,
  "user": {"seat": 0.3},
  "robot": {"look_at": [0.1, 0.2, 0.0]},
  "objects": [
    {"name": "tall block", "shape": "block", "size": [0.04, 0.05, 0.07], "color": "green", "mass": 0.2,
     "position": [0.1, -0.2]},
    {"name": "odd ball", "shape": "ball", "size": 0.05, "color": [10, 120, 200], "mass": 0.07,
     "position": [-0.15, 0.25], "velocity": [0.1, -0.05, 0.0]}
  ]
})";

//! The scene kTwoObjects describes, written in code.
Scene TwoObjects() {
  Scene scene;
  scene.name = "two on the table";
  scene.description = "a tall block and a ball rolling away";
  scene.seconds = 4.0;
  scene.seat = 0.3;
  scene.look_at = {0.1, 0.2, 0.0};
  SceneObject block;
  block.name = "tall block";
  block.shape = PlantShape::kBlock;
  block.size = {0.04, 0.05, 0.07};
  block.colour = {"green", {30, 170, 50}};
  block.mass = 0.2;
  block.position = {0.1, -0.2};
  SceneObject ball;
  ball.name = "odd ball";
  ball.shape = PlantShape::kBall;
  ball.size = Eigen::Vector3d::Constant(0.05);
  ball.colour = {"", {10, 120, 200}};
  ball.mass = 0.07;
  ball.position = {-0.15, 0.25};
  ball.velocity = {0.1, -0.05, 0.0};
  scene.objects = {block, ball};
  return scene;
}

SceneObject Ball(std::string name, double x, double y) {
  SceneObject ball;
  ball.name = std::move(name);
  ball.shape = PlantShape::kBall;
  ball.size = Eigen::Vector3d::Constant(0.06);
  ball.colour = {"red", {200, 30, 30}};
  ball.mass = 0.05;
  ball.position = {x, y};
  return ball;
}

SceneObject Block(std::string name, double x, double y, double mass = 0.1) {
  SceneObject block;
  block.name = std::move(name);
  block.size = Eigen::Vector3d::Constant(0.05);
  block.colour = {"blue", {40, 60, 220}};
  block.mass = mass;
  block.position = {x, y};
  return block;
}

//! One object and a script, the robot watching the table's centre, the user in the middle.
Scene OneObject(const SceneObject& object, std::vector<SceneAction> actions, double seconds = 10.0) {
  Scene scene;
  scene.name = "one object";
  scene.seconds = seconds;
  scene.objects = {object};
  scene.actions = std::move(actions);
  return scene;
}

//! Field by field: SceneObject's == needs TrueColour's, which plant_config.hpp does not define.
void ExpectSameScene(const Scene& a, const Scene& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  EXPECT_EQ(a.description, b.description) << what;
  EXPECT_EQ(a.seconds, b.seconds) << what;
  EXPECT_EQ(a.seat, b.seat) << what;
  EXPECT_EQ(a.look_at, b.look_at) << what;
  ASSERT_EQ(a.objects.size(), b.objects.size()) << what;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.shape, y.shape) << what << " " << x.name;
    EXPECT_EQ(x.size, y.size) << what << " " << x.name;
    EXPECT_EQ(x.colour.name, y.colour.name) << what << " " << x.name;
    EXPECT_EQ(x.colour.rgb, y.colour.rgb) << what << " " << x.name;
    EXPECT_EQ(x.mass, y.mass) << what << " " << x.name;
    EXPECT_EQ(x.position, y.position) << what << " " << x.name;
    EXPECT_EQ(x.velocity, y.velocity) << what << " " << x.name;
  }
  EXPECT_EQ(a.actions, b.actions) << what;
}

//! The raw bytes of the sensors after the latest step.
std::vector<unsigned char> SensorBytes(const TabletopScenario& s) {
  std::vector<unsigned char> bytes;
  testing::AppendSensorBytes(s, bytes);
  return bytes;
}

//! How far `point` lies off the camera's optical axis (its z), in m.
double OffAxis(const Plant& plant, const Eigen::Vector3d& point) {
  const Eigen::Vector3d p_C = PlantTruth(plant).camera_pose().inverse() * point;
  EXPECT_GT(p_C.z(), 0.0) << "in front of the camera";
  return p_C.head<2>().norm();
}

Eigen::Vector2d TableXY(const TabletopScenario& s, PlantObjectIndex i) {
  return PlantTruth(s.plant()).object(i).position.head<2>();
}

TEST(SceneScenarioTest, TheFileAndTheCodeDescribeTheSameScene) {
  const std::expected<Scene, SceneError> parsed = ParseScene(kTwoObjects);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message();
  ExpectSameScene(*parsed, TwoObjects(), "the file");
}

TEST(SceneScenarioTest, AtStepZeroThePlantHoldsTheScenesObjectsExactly) {
  const Scene scene = *ParseScene(kTwoObjects);
  const auto s = MakeSceneScenario(scene, kSeed);
  const PlantTruth truth(s->plant());
  ASSERT_EQ(truth.object_count(), 2);
  for (PlantObjectIndex i = 0; i < 2; ++i) {
    const SceneObject& want = scene.objects[i];
    const PlantObjectSpec& spec = truth.object_spec(i);
    EXPECT_EQ(spec.name, want.name);
    EXPECT_EQ(spec.shape, want.shape);
    EXPECT_EQ(spec.size, want.size);
    EXPECT_EQ(spec.mass, want.mass);
    EXPECT_EQ(spec.colour.name, want.colour.name);
    EXPECT_EQ(spec.colour.rgb, want.colour.rgb);
    const ObjectTruth body = truth.object(i);
    // Resting on the table top: the centre half the height up.
    EXPECT_EQ(body.position, Eigen::Vector3d(want.position.x(), want.position.y(), want.size.z() / 2.0)) << want.name;
    EXPECT_EQ(body.velocity, want.velocity) << want.name;
    EXPECT_TRUE(body.orientation.isApprox(Eigen::Quaterniond::Identity()));
  }
  EXPECT_EQ(truth.user_head().y(), scene.seat);
  EXPECT_EQ(truth.user_hand().translation().y(), UserSpec{}.hand_rest.y() + scene.seat) << "the hand rests by the seat";
  const double off_axis = OffAxis(s->plant(), scene.look_at);
  std::printf("look_at at the start: %.5f m off the camera's axis\n", off_axis);
  EXPECT_LT(off_axis, 2e-3) << "the camera watches look_at";
}

TEST(SceneScenarioTest, AnInitialVelocitySetsTheObjectRolling) {
  const auto s = MakeSceneScenario(TwoObjects(), kSeed);
  const Eigen::Vector2d start = TableXY(*s, 1);
  s->RunUntil(0.5);
  const Eigen::Vector2d moved = TableXY(*s, 1) - start;
  // Observed (0.009, −0.002) m: the table's friction and rolling resistance stop it within 0.3 s.
  std::printf("rolling ball: moved (%.4f, %.4f) m in 0.5 s\n", moved.x(), moved.y());
  EXPECT_GT(moved.x(), 0.005);
  EXPECT_LT(moved.y(), -0.001);
  EXPECT_LT(PlantTruth(s->plant()).object(1).velocity.norm(), 1e-3) << "come to rest";
  EXPECT_EQ(TableXY(*s, 0), TwoObjects().objects[0].position) << "the block stays put";
}

// Along W's axes: the plant's contacts approximate friction by a pyramid aligned with them, so
// an object dragged or pushed at a slant slips sideways from under the hand.
TEST(SceneScenarioTest, ADragBringsTheObjectNearItsTarget) {
  for (const Eigen::Vector2d& to :
       {Eigen::Vector2d(0.15, 0.1), Eigen::Vector2d(-0.3, 0.1), Eigen::Vector2d(-0.1, 0.35), Eigen::Vector2d(-0.1, -0.15)}) {
    for (const SceneObject& object : {Ball("token", -0.1, 0.1), Block("token", -0.1, 0.1)}) {
      const auto s = MakeSceneScenario(OneObject(object, {Drag("token", to, 0.15)}), kSeed);
      s->RunUntil(8.0);
      const double miss = (TableXY(*s, 0) - to).norm();
      // Observed 9 mm for a ball, 4 mm for a block, whichever way.
      std::printf("drag %s to (%.2f, %.2f): ends %.4f m off\n", object.shape == PlantShape::kBall ? "ball" : "block",
                  to.x(), to.y(), miss);
      EXPECT_LT(miss, 0.02) << to.transpose();
      EXPECT_LT((PlantTruth(s->plant()).user_hand().translation() - UserSpec{}.hand_rest).norm(), 0.005)
          << "the hand went back to rest";
    }
  }
}

TEST(SceneScenarioTest, APushBringsABlockToItsTargetAndFlicksABallPastIt) {
  for (const Eigen::Vector2d& to : {Eigen::Vector2d(0.15, 0.1), Eigen::Vector2d(-0.1, -0.15)}) {
    const auto block = MakeSceneScenario(OneObject(Block("token", -0.1, 0.1), {Push("token", to, 0.2)}), kSeed);
    block->RunUntil(8.0);
    const double miss = (TableXY(*block, 0) - to).norm();
    const auto ball = MakeSceneScenario(OneObject(Ball("token", -0.1, 0.1), {Push("token", to, 0.2)}), kSeed);
    ball->RunUntil(8.0);
    const Eigen::Vector2d direction = (to - Eigen::Vector2d(-0.1, 0.1)).normalized();
    const Eigen::Vector2d past = TableXY(*ball, 0) - to;
    // Observed: the block 3 mm off; the ball rolls on 0.195 m, straight.
    std::printf("push to (%.2f, %.2f): block ends %.4f m off, ball rolls %.4f m past\n", to.x(), to.y(), miss,
                past.dot(direction));
    EXPECT_LT(miss, 0.01) << to.transpose();
    EXPECT_GT(past.dot(direction), 0.1) << to.transpose();
    EXPECT_LT(std::abs(past.x() * direction.y() - past.y() * direction.x()), 0.005) << "along the push";
  }
}

TEST(SceneScenarioTest, AHoverBringsTheHandToThePointAndBack) {
  const Eigen::Vector3d point(0.1, 0.0, 0.25);
  const auto s = MakeSceneScenario(OneObject(Block("blue block", -0.2, -0.3), {Hover(point, 1.0, 0.5)}), kSeed);
  const PlantTruth truth(s->plant());
  s->RunUntil(2.5);  // 0.5 s in, 1.5 s there, halfway through the hover
  const double there = (truth.user_hand().translation() - point).norm();
  s->RunUntil(6.0);
  const double back = (truth.user_hand().translation() - UserSpec{}.hand_rest).norm();
  std::printf("hover: %.4f m from the point, then %.4f m from rest\n", there, back);
  EXPECT_LT(there, 0.005);  // observed under 0.1 mm, both
  EXPECT_LT(back, 0.005);
}

TEST(SceneScenarioTest, AMoveSeatTakesTheHeadAndHandToTheNewSeat) {
  const auto s = MakeSceneScenario(OneObject(Block("blue block", -0.2, -0.3), {MoveSeat(-0.3, 2.0, 0.5)}), kSeed);
  const PlantTruth truth(s->plant());
  s->RunUntil(0.5);
  EXPECT_EQ(truth.user_head().y(), 0.0);
  s->RunUntil(3.0);
  const Eigen::Vector3d rest = UserSpec{}.hand_rest + Eigen::Vector3d(0.0, -0.3, 0.0);
  const double hand = (truth.user_hand().translation() - rest).norm();
  std::printf("move_seat: head at y %.6f, hand %.4f m from the new rest\n", truth.user_head().y(), hand);
  EXPECT_NEAR(truth.user_head().y(), -0.3, 1e-9);
  EXPECT_LT(hand, 0.005);  // observed under 0.1 mm
}

TEST(SceneScenarioTest, ALookAtTurnsTheCameraToThePoint) {
  const Eigen::Vector3d point(-0.1, 0.35, 0.0);
  const auto s = MakeSceneScenario(OneObject(Block("blue block", -0.2, -0.3), {LookAt(point)}), kSeed);
  const double before = OffAxis(s->plant(), point);
  while (s->robot_busy() && s->seconds() < 5.0) s->Step();
  ASSERT_EQ(s->robot_log().size(), 1u);
  EXPECT_TRUE(s->robot_log()[0].outcome.ok()) << s->robot_log()[0].outcome.reason;
  s->RunUntil(s->seconds() + 0.5);
  const double after = OffAxis(s->plant(), point);
  std::printf("look_at: %.4f m off the axis before, %.4f m after\n", before, after);
  EXPECT_GT(before, 0.2);  // observed 0.36 m
  EXPECT_LT(after, 0.005);  // observed 0.6 mm
}

TEST(SceneScenarioTest, AWeighReadsTheObjectsMass) {
  const auto s = MakeSceneScenario(OneObject(Block("blue block", -0.15, 0.1, 0.15), {Weigh("blue block")}), kSeed);
  while (s->robot_busy() && s->seconds() < 30.0) s->Step();
  ASSERT_EQ(s->robot_log().size(), 1u);
  const RobotRecord& weigh = s->robot_log()[0];
  EXPECT_EQ(weigh.procedure, "weigh");
  ASSERT_TRUE(weigh.outcome.ok()) << weigh.outcome.reason;
  std::printf("weigh: %.4f kg (spread %.4f) for 0.15 kg, done at %.2f s\n", weigh.outcome.value, weigh.outcome.spread,
              static_cast<double>(weigh.end_step) * kControlPeriodSeconds);
  EXPECT_NEAR(weigh.outcome.value, 0.15, 0.03);  // observed 0.142 kg
}

TEST(SceneScenarioTest, AnActionsAtDelaysItAndNothingMovesBefore) {
  const SceneObject ball = Ball("red ball", -0.1, 0.1);
  const Scene idle = OneObject(ball, {});
  const Scene delayed = OneObject(ball, {Drag("red ball", {0.15, 0.1}, 0.15, 2.0), LookAt({-0.1, 0.35, 0.0}, 1.0)});
  const auto a = MakeSceneScenario(idle, kSeed), b = MakeSceneScenario(delayed, kSeed);
  const PlantTruth truth_a(a->plant()), truth_b(b->plant());
  const auto hand = [](const PlantTruth& t) -> Eigen::Vector3d { return t.user_hand().translation(); };
  // Until the step an action is due on, the run is the idle scene's, bit for bit.
  while (b->step_count() < 200) {
    a->Step();
    b->Step();
    ASSERT_EQ(SensorBytes(*a), SensorBytes(*b)) << "step " << b->step_count();
  }
  a->Step();
  b->Step();
  EXPECT_NE(truth_a.joint_angles(), truth_b.joint_angles()) << "the look_at starts on step 200";
  while (b->step_count() < 400) {
    a->Step();
    b->Step();
    ASSERT_EQ(hand(truth_a), hand(truth_b)) << "step " << b->step_count();
  }
  a->Step();
  b->Step();
  EXPECT_NE(hand(truth_a), hand(truth_b)) << "the drag starts on step 400";
  b->RunUntil(10.0);
  EXPECT_LT((TableXY(*b, 0) - Eigen::Vector2d(0.15, 0.1)).norm(), 0.02) << "and the drag is done";
}

TEST(SceneScenarioTest, APushAmidCommandsWaitsForTimeToPassAndCanPushOffTheEdge) {
  SceneAction push = Push("blue block", {-0.1, 0.7}, 0.35, 1.0);
  push.amid_commands = true;
  SceneAction again = Push("blue block", {-0.1, 0.2}, 0.35, 6.0);
  again.amid_commands = true;
  const auto s = MakeSceneScenario(OneObject(Block("blue block", -0.1, 0.45), {push, again}), kSeed);
  EXPECT_FALSE(s->script_running()) << "what waits for the commands' time does not hold the clock";
  s->RunUntil(1.1);
  EXPECT_TRUE(s->script_running()) << "once due, the hand's motion does";
  s->RunUntil(6.0);
  const Eigen::Vector3d fell = PlantTruth(s->plant()).object(0).position;
  std::printf("pushed off: the block at (%.3f, %.3f, %.3f)\n", fell.x(), fell.y(), fell.z());
  EXPECT_LT(fell.z(), -0.1) << "off the table and falling";
  s->Step();
  EXPECT_TRUE(s->plant().user().idle()) << "the user leaves alone what is no longer on the table";
}

TEST(SceneScenarioTest, ADragAimsAtItsObjectWhereItLiesWhenItFallsDue) {
  // The push takes the block 0.15 m along y; the drag, due later, pulls it from there along x.
  const Eigen::Vector2d pushed(-0.1, 0.15), to(0.15, 0.15);
  const Scene scene = OneObject(Block("token", -0.1, 0.0), {Push("token", pushed, 0.2), Drag("token", to, 0.15, 5.0)});
  const auto s = MakeSceneScenario(scene, kSeed);
  s->RunUntil(5.0);
  const double moved = (TableXY(*s, 0) - scene.objects[0].position).norm();
  s->RunUntil(12.0);
  const double miss = (TableXY(*s, 0) - to).norm();
  std::printf("pushed %.3f m, then dragged to %.4f m from the target\n", moved, miss);
  ASSERT_GT(moved, 0.1) << "the block must have left where the scene laid it out";
  EXPECT_LT(miss, 0.02);
}

TEST(SceneScenarioTest, AnActionNamingNoObjectIsRefused) {
  const Scene scene = OneObject(Ball("red ball", -0.1, 0.1), {Weigh("blue block")});
  EXPECT_THROW(MakeSceneScenario(scene, kSeed), std::invalid_argument);
}

TEST(SceneScenarioTest, SameSceneAndSeedSameRunAnotherSeedOnlyOtherNoise) {
  const Scene scene = OneObject(Ball("red ball", -0.1, 0.1), {Drag("red ball", {0.15, 0.1}, 0.15)});
  const auto run = [&scene](std::uint64_t seed) {
    const auto s = MakeSceneScenario(scene, seed);
    std::vector<unsigned char> bytes;
    for (int i = 0; i < 600; ++i) {
      s->Step();
      const std::vector<unsigned char> step = SensorBytes(*s);
      bytes.insert(bytes.end(), step.begin(), step.end());
    }
    return std::pair(bytes, PlantTruth(s->plant()).object(0).position);
  };
  EXPECT_EQ(run(kSeed), run(kSeed));
  EXPECT_NE(run(kSeed).first, run(kSeed + 1).first);
  const auto other = MakeSceneScenario(scene, kSeed + 1);
  EXPECT_EQ(PlantTruth(other->plant()).object(0).position, Eigen::Vector3d(-0.1, 0.1, 0.03)) << "the same layout";
}

TEST(SceneScenarioTest, EveryBuiltInIsAValidSceneNamedAsTheRegistryHasIt) {
  for (const ScenarioInfo& info : TabletopScenarios()) {
    for (std::uint64_t seed : {1u, 2u, 7u}) {
      const std::optional<Scene> scene = BuiltInScene(info.name, seed);
      ASSERT_TRUE(scene.has_value()) << info.name;
      EXPECT_EQ(scene->name, info.name);
      EXPECT_EQ(scene->description, info.description);
      EXPECT_EQ(scene->seconds, info.default_seconds);
      const std::optional<SceneError> error = ValidateScene(*scene);
      EXPECT_FALSE(error.has_value()) << info.name << " seed " << seed << ": " << error->message();
      const std::expected<Scene, SceneError> reread = ParseScene(SceneToJson(*scene));
      ASSERT_TRUE(reread.has_value()) << info.name << ": " << reread.error().message();
      ExpectSameScene(*reread, *scene, info.name + " through a scene file");
    }
  }
  EXPECT_FALSE(BuiltInScene("no_such_scenario", 1).has_value());
}

TEST(SceneScenarioTest, EveryBuiltInRunsAsItsScene) {
  for (const ScenarioInfo& info : TabletopScenarios()) {
    const auto built_in = MakeTabletopScenario(info.name, 11);
    const auto from_scene = MakeSceneScenario(*BuiltInScene(info.name, 11), 11);
    for (int i = 0; i < 400; ++i) {
      built_in->Step();
      from_scene->Step();
      ASSERT_EQ(SensorBytes(*built_in), SensorBytes(*from_scene)) << info.name << " step " << i;
    }
  }
}

}  // namespace
}  // namespace simrip
