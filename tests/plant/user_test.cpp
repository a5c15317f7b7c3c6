// SimRip — the user across the table: the script's timing, the hand's servo, and the hand
// moving a ball only through contact.
#include "plant/plant.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

constexpr double kBallRadius = 0.03;

PlantObjectSpec Ball(const Eigen::Vector3d& centre) {
  return {"ball", PlantShape::kBall, Eigen::Vector3d::Constant(2 * kBallRadius), 0.05, {"red", {200, 30, 30}}, centre};
}

void RunFor(Plant& plant, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / kControlPeriodSeconds); ++i) plant.Step({});
}

TEST(UserTest, HandFollowsItsScriptAndTheHeadItsSeat) {
  Plant plant(PlantConfig{});
  const PlantTruth truth(plant);
  EXPECT_LT((truth.user_head() - Eigen::Vector3d(0.75, 0.0, 0.35)).norm(), 1e-12);
  const Eigen::Vector3d goal(0.3, -0.2, 0.15);
  plant.user().MoveHand(goal, 1.0, 0.5);
  plant.user().MoveSeat(-0.3, 2.0);
  RunFor(plant, 1.0);
  EXPECT_GT(truth.user_head().y(), -0.3);  // still on its way
  RunFor(plant, 1.2);
  EXPECT_LT((truth.user_hand().translation() - goal).norm(), 2e-3);
  EXPECT_NEAR(Eigen::AngleAxisd(truth.user_hand().linear()).angle(), 0.5, 1e-9);
  EXPECT_LT((truth.user_head() - Eigen::Vector3d(0.75, -0.3, 0.35)).norm(), 1e-12);
  EXPECT_TRUE(plant.user().idle());
}

TEST(UserTest, PressedHandDragsABallAlongItsPath) {
  Plant plant(PlantConfig{});
  const PlantTruth truth(plant);
  const Eigen::Vector3d start(-0.05, 0.1, kBallRadius);
  const PlantObjectIndex ball = plant.AddObject(Ball(start));
  const UserSpec& spec = plant.config().user;
  const Eigen::Vector3d over = HandBehindBall(spec, start, kBallRadius, 0.0);
  plant.user().MoveHand(over + Eigen::Vector3d(0, 0, 0.05), 1.5).Press(1.0, 1.5).Drag({{0.25, 0.1}}, 0.15).Lift(0.1, 0.5);
  double max_step = 0.0;
  Eigen::Vector3d last = start;
  for (int i = 0; i < 1400; ++i) {
    plant.Step({});
    max_step = std::max(max_step, (truth.object(ball).position - last).norm());
    last = truth.object(ball).position;
  }
  const Eigen::Vector3d end = truth.object(ball).position;
  std::printf("ball from (%.3f, %.3f) to (%.3f, %.3f, %.3f), largest step %.4f m\n", start.x(), start.y(), end.x(), end.y(), end.z(), max_step);
  EXPECT_GT(end.x() - start.x(), 0.25);
  EXPECT_NEAR(end.y(), start.y(), 0.02);
  EXPECT_NEAR(end.z(), kBallRadius, 2e-3);
  EXPECT_LT(max_step, 0.005);  // 0.5 m/s at most: carried, never thrown or teleported
  EXPECT_GT(truth.user_hand().translation().z(), 0.15);  // lifted away afterwards
}

}  // namespace
}  // namespace simrip
