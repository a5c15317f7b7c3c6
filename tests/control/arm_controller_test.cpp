// SimRip — the motion loop against the plant: tracking, settling, gravity compensation,
// training mode and gestures. Errors are measured on the plant's truth.
#include "control/arm_controller.hpp"

#include <gtest/gtest.h>

#include "control/gesture.hpp"
#include "tests/control/plant_loop.hpp"

namespace simrip {
namespace {

using testing::ReadyConfig;
using testing::RunController;

TEST(ArmControllerTest, TracksMinimumJerkPathsAndSettlesOnTheTarget) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  const PlantTruth truth(plant);
  const Eigen::Vector3d down(0, 0, -1);
  double worst = 0.0;
  for (const Eigen::Vector3d& goal : {Eigen::Vector3d(-0.1, 0.25, 0.1), Eigen::Vector3d(-0.25, -0.2, 0.05),
                                       Eigen::Vector3d(0.0, 0.0, 0.15)}) {
    const double duration = 1.5;
    ASSERT_TRUE(controller.MoveTo({goal, down, std::nullopt}, duration).ok());
    RunController(plant, controller, duration, [&] {
      worst = std::max(worst, (truth.grasp_point() - controller.reach_target()->position).norm());
    });
    RunController(plant, controller, 1.0);
    EXPECT_LT((truth.grasp_point() - goal).norm(), 0.01);
  }
  // With the target's velocity fed forward, the loop lags by about acceleration / ω². Minimum
  // jerk over 0.45 m in 1.5 s peaks at 5.77 · 0.45 / 1.5² ≈ 1.2 m/s², so ≈ 3 mm at ω = 20 rad/s;
  // 1 cm leaves room for the IK's per-tick lag and the arm's coupling.
  EXPECT_LT(worst, 0.01);
  std::printf("worst tracking error %.4f m\n", worst);
}

TEST(ArmControllerTest, APausedMoveStopsWhereItIsAndGoesOnToTheSameEnd) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  const PlantTruth truth(plant);
  const Eigen::Vector3d goal(-0.2, 0.2, 0.1);
  ASSERT_TRUE(controller.MoveTo({goal, Eigen::Vector3d(0, 0, -1), std::nullopt}, 2.0).ok());
  EXPECT_LT((controller.WayAhead().second - goal).norm(), 1e-6);
  RunController(plant, controller, 0.8);
  controller.Pause(true);
  RunController(plant, controller, 0.3);  // the arm comes to rest
  const Eigen::Vector3d stopped = truth.grasp_point();
  RunController(plant, controller, 2.0);
  EXPECT_LT((truth.grasp_point() - stopped).norm(), 0.003) << "a paused arm drifted";
  EXPECT_GT((truth.grasp_point() - goal).norm(), 0.05) << "the arm went on while paused";
  EXPECT_FALSE(controller.motion_done());
  EXPECT_LT((controller.WayAhead().first - stopped).norm(), 0.005);
  controller.Pause(false);
  RunController(plant, controller, 2.0);
  EXPECT_TRUE(controller.motion_done());
  EXPECT_LT((truth.grasp_point() - goal).norm(), 0.01);
}

TEST(ArmControllerTest, RefusesUnreachableGoalsAndKeepsHolding) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  const IkResult r = controller.MoveTo({{0.4, 0.5, 0.0}, Eigen::Vector3d(0, 0, -1), std::nullopt}, 1.0);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  const Eigen::Vector3d before = PlantTruth(plant).grasp_point();
  RunController(plant, controller, 1.0);
  EXPECT_LT((PlantTruth(plant).grasp_point() - before).norm(), 0.005);
}

TEST(ArmControllerTest, GravityCompensationHoldsPosesForTenSeconds) {
  const ArmModel arm = ArmModel::Ripley();
  JointVector bent;
  bent << 0.4, 0.9, -0.3, 0.8, 0.2, 0.9, -0.3;
  JointVector reach;
  reach << -0.5, 1.3, 0.2, 0.3, -0.1, 0.6, 0.5;
  for (const JointVector& q : {testing::ReadyPose(), bent, reach}) {
    PlantConfig config = ReadyConfig();
    config.initial_angles = q;
    Plant plant(config);
    ArmController controller(arm, plant.sensors());
    controller.StartTraining();
    const Eigen::Vector3d start = PlantTruth(plant).grasp_point();
    RunController(plant, controller, 10.0);
    const double drift = (PlantTruth(plant).grasp_point() - start).norm();
    EXPECT_LT(drift, 0.01);
    std::printf("drift in 10 s: %.4f m\n", drift);
  }
}

TEST(ArmControllerTest, TrainingModeYieldsToAPushAndStaysWhereLeft) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  controller.StartTraining();
  const PlantTruth truth(plant);
  const Eigen::Vector3d start = truth.grasp_point();
  GestureRecorder recorder;
  // A hand pushes the head toward +y for 0.6 s, then lets go.
  for (int i = 0; i < 400; ++i) {
    if (i < 120) plant.Push(ArmPart::kHead, Eigen::Vector3d(0, 2.0, 0), truth.head_pose().translation());
    plant.Step(controller.Tick(plant.sensors()));
    recorder.Observe(plant.sensors());
  }
  const Eigen::Vector3d left = truth.grasp_point();
  EXPECT_GT(left.y() - start.y(), 0.05);
  RunController(plant, controller, 2.0);
  EXPECT_LT((truth.grasp_point() - left).norm(), 0.01);

  // Replay the recorded gesture toward a new end point.
  const Gesture& gesture = recorder.gesture();
  ASSERT_GT(gesture.samples.size(), 30u);
  controller.Hold();
  const Eigen::Vector3d now = ForwardKinematics(plant.config().arm, controller.joint_target()).grasp_W;
  const Eigen::Vector3d end = now + Eigen::Vector3d(0.05, -0.1, -0.05);
  controller.Follow(RetargetGesture(plant.config().arm, gesture, now, end), gesture.duration());
  RunController(plant, controller, gesture.duration() + 1.5);
  EXPECT_LT((truth.grasp_point() - end).norm(), 0.01);
}

}  // namespace
}  // namespace simrip
