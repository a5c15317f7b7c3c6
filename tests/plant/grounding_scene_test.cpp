// SimRip — the "grounding" scene in the plant's true terms, for every seed 0..19: a valid scene
// of six named objects as plant/scenarios/grounding.cpp designs them; run, the user's true head
// before and after the seat move puts the heavy and light blue blocks, the red block and the
// blue ball on the user's left before and on their right after, the other heavy blue block the
// other way round, each ≥ 5 cm from the dividing line; the robot sees the user at both seats and
// every object at the end, and nothing is moved. And the arm can weigh the look-alike pair and
// touch the heavy one from where the script leaves it.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "plant/scenarios/scene_file.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tests/plant/camera_truth.hpp"

namespace simrip {
namespace {

//! Metres each object keeps from the user's left/right dividing line at both seats: the
//! relations' 2 cm dead band plus the model's position error, with room to spare.
constexpr double kSideMargin = 0.05;

//! When the seat move starts, and a moment before it.
constexpr double kMoveStart = 4.0;
constexpr double kBeforeMove = 3.9;

const SceneObject& Named(const Scene& scene, const std::string& name) {
  for (const SceneObject& object : scene.objects) {
    if (object.name == name) return object;
  }
  throw std::runtime_error("the scene has no " + name);
}

//! Metres by which `p` lies left of a user with their head at `head`, facing the table centre
//! as query/viewer.hpp takes them to: negative on their right.
double LeftOfUser(const Eigen::Vector3d& head, const Eigen::Vector3d& p) {
  const Eigen::Vector2d gaze = -head.head<2>().normalized();
  const Eigen::Vector2d left(-gaze.y(), gaze.x());
  return left.dot(p.head<2>() - head.head<2>());
}

//! True if all eight corners of the object's bounding box lie in the camera's view.
bool WhollyInView(const Plant& plant, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d offset((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5, (corner & 4) ? 0.5 : -0.5);
    if (!testing::InView(plant, centre + offset.cwiseProduct(size))) return false;
  }
  return true;
}

TEST(GroundingSceneTest, EverySeedLaysOutAValidSceneOfSixNamedObjects) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::optional<Scene> scene = BuiltInScene("grounding", seed);
    ASSERT_TRUE(scene.has_value());
    const std::optional<SceneError> error = ValidateScene(*scene);
    EXPECT_FALSE(error.has_value()) << error->message();
    EXPECT_LE(scene->seconds, 15.0);
    ASSERT_EQ(scene->objects.size(), 6u);
    const SceneObject& heavy = Named(*scene, "heavy blue");
    const SceneObject& light = Named(*scene, "light blue");
    const SceneObject& other = Named(*scene, "other heavy blue");
    const SceneObject& red = Named(*scene, "red block");
    const SceneObject& ball = Named(*scene, "blue ball");
    const SceneObject& green = Named(*scene, "green ball");
    for (const SceneObject* block : {&heavy, &light, &other, &red}) {
      EXPECT_EQ(block->shape, PlantShape::kBlock) << block->name;
      EXPECT_EQ(block->size, heavy.size) << block->name << ": the blocks are one size";
    }
    for (const SceneObject* blue : {&heavy, &light, &other, &ball}) EXPECT_EQ(blue->colour.name, "blue") << blue->name;
    EXPECT_EQ(red.colour.name, "red");
    EXPECT_EQ(ball.shape, PlantShape::kBall);
    EXPECT_EQ(green.shape, PlantShape::kBall);
    EXPECT_EQ(green.colour.name, "green");
    for (const SceneObject* kg : {&heavy, &other, &red}) {
      EXPECT_GE(kg->mass, 0.18) << kg->name;
      EXPECT_LE(kg->mass, 0.25) << kg->name;
    }
    EXPECT_GE(light.mass, 0.05);
    EXPECT_LE(light.mass, 0.1);
    for (std::size_t i = 0; i < scene->objects.size(); ++i) {
      const SceneObject& object = scene->objects[i];
      EXPECT_TRUE(object.position.x() >= kWorkspaceXMin && object.position.x() <= kWorkspaceXMax &&
                  std::abs(object.position.y()) <= kWorkspaceHalfY)
          << object.name << " at " << object.position.transpose() << " is outside the arm's workspace";
      for (std::size_t j = i + 1; j < scene->objects.size(); ++j) {
        EXPECT_GE((object.position - scene->objects[j].position).norm(), 0.08)
            << object.name << " and " << scene->objects[j].name;
      }
    }
  }
}

TEST(GroundingSceneTest, TheUsersLeftSwapsWithTheSeatInTheTruthAndTheRobotSeesItAll) {
  const std::map<std::string, std::pair<bool, bool>> kLeftBeforeAndAfter{
      {"heavy blue", {true, false}}, {"light blue", {true, false}}, {"red block", {true, false}},
      {"blue ball", {true, false}},  {"other heavy blue", {false, true}}, {"green ball", {true, true}},
  };
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene scene = *BuiltInScene("grounding", seed);
    const auto s = MakeTabletopScenario("grounding", seed);
    const PlantTruth truth(s->plant());
    std::vector<Eigen::Vector3d> start;
    for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) start.push_back(truth.object(i).position);
    bool head_seen_before = false, head_seen_after = false;
    Eigen::Vector3d head_before = Eigen::Vector3d::Zero();
    while (s->seconds() < scene.seconds - 1e-9) {
      s->Step();
      const bool head_in_view = testing::InView(s->plant(), truth.user_head());
      (s->seconds() < kMoveStart ? head_seen_before : head_seen_after) |= head_in_view;
      if (std::abs(s->seconds() - kBeforeMove) < 1e-9) head_before = truth.user_head();
    }
    const Eigen::Vector3d head_after = truth.user_head();
    EXPECT_LT(head_before.y(), -0.5) << "the user starts at the robot's right end of the far side";
    EXPECT_GT(head_after.y(), 0.5) << "and ends at its left end";
    EXPECT_TRUE(head_seen_before) << "the robot glances at the user before the move";
    EXPECT_TRUE(head_seen_after) << "and after it";
    for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
      const std::string& name = truth.object_spec(i).name;
      const Eigen::Vector3d p = truth.object(i).position;
      const auto [left_before, left_after] = kLeftBeforeAndAfter.at(name);
      const double before = LeftOfUser(head_before, p), after = LeftOfUser(head_after, p);
      EXPECT_GE(left_before ? before : -before, kSideMargin) << name << " before the move: " << before << " m";
      EXPECT_GE(left_after ? after : -after, kSideMargin) << name << " after the move: " << after << " m";
      EXPECT_LT((p - start[i]).norm(), 1e-3) << name << " should stay put";
      EXPECT_TRUE(WhollyInView(s->plant(), p, truth.object_spec(i).size)) << name << " in the camera's view at the end";
    }
    EXPECT_FALSE(s->robot_busy());
    EXPECT_TRUE(s->plant().user().idle()) << "the user sits still at the end";
    for (const RobotRecord& record : s->robot_log()) EXPECT_TRUE(record.outcome.ok()) << record.procedure;
  }
}

TEST(GroundingSceneTest, TheRobotCanWeighTheLookAlikePairAndTouchTheHeavyOne) {
  // Both ways round of the pair (seeds 0 and 3: the heavy block the farther; 7 and 9: nearer).
  for (std::uint64_t seed : {0u, 3u, 7u, 9u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene scene = *BuiltInScene("grounding", seed);
    const auto s = MakeTabletopScenario("grounding", seed);
    s->RunUntil(scene.seconds);
    const PlantTruth truth(s->plant());
    auto run = [&](auto make) {
      std::optional<ProcedureOutcome> outcome;
      EXPECT_TRUE(s->TryRun(make, [&](const RobotRecord& record) { outcome = record.outcome; }));
      while (s->robot_busy()) s->Step();
      EXPECT_TRUE(outcome && outcome->ok()) << (outcome ? outcome->reason : "no outcome");
      return outcome.value_or(ProcedureOutcome{});
    };
    auto weigh = [&](PlantObjectIndex i) {
      const Eigen::Vector3d centre = truth.object(i).position, size = truth.object_spec(i).size;
      return run([=](Skills& skills) { return skills.Weigh(centre, size); }).value;
    };
    const double heavy = weigh(0), light = weigh(1);
    EXPECT_NEAR(heavy, scene.objects[0].mass, 0.03);
    EXPECT_NEAR(light, scene.objects[1].mass, 0.03);
    const Eigen::Vector3d top = truth.object(0).position + Eigen::Vector3d(0, 0, truth.object_spec(0).size.z() / 2);
    run([=](Skills& skills) { return skills.Touch(top); });
  }
}

}  // namespace
}  // namespace simrip
