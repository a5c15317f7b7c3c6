// SimRip — tests of the ground-truth plant: conventions, physics, sensors, determinism.
#include "plant/plant.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "robot/dynamics.hpp"
#include "tests/plant/hold_torques.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

JointVector Pose() {
  JointVector q;
  q << 0.3, 0.9, -0.2, 0.8, 0.1, 0.9, -0.3;
  return q;
}

using testing::HoldTorques;

PlantConfig Quiet(const JointVector& q) {
  PlantConfig config;
  config.initial_angles = q;
  config.joint_angle_noise = config.joint_torque_noise = config.gripper_noise = 0.0;
  return config;
}

TEST(PlantTest, JointAnglesReadAsTheModelsAnglesAndBodiesSitWhereKinematicsSays) {
  Plant plant(Quiet(Pose()));
  const PlantTruth truth(plant);
  EXPECT_LT((truth.joint_angles() - Pose()).norm(), 1e-9);
  EXPECT_LT((plant.sensors().joint_angles - Pose()).norm(), 1e-9);
  const ArmFrames f = ForwardKinematics(plant.config().arm, Pose());
  EXPECT_LT((truth.head_pose().translation() - f.X_WH.translation()).norm(), 1e-9);
  EXPECT_LT((truth.grasp_point() - f.grasp_W).norm(), 1e-9);
  EXPECT_NEAR(truth.gripper_opening(), plant.config().arm.gripper.max_opening, 1e-9);
}

TEST(PlantTest, PositiveTorqueTurnsAJointPositively) {
  Plant plant(Quiet(JointVector::Zero()));
  ActuatorCommand command;
  command.torque[0] = 1.0;
  for (int i = 0; i < 20; ++i) plant.Step(command);
  EXPECT_GT(PlantTruth(plant).joint_angles()[0], 0.01);
}

TEST(PlantTest, ModelGravityTorquesHoldTheArmStill) {
  // The plant's bodies come from the same model, so its gravity torques cancel gravity. The
  // fingers must be held open: left free, a tilted head lets one slide and shifts the load.
  Plant plant(Quiet(Pose()));
  ActuatorCommand command;
  command.gripper_force = -3.0;
  for (int i = 0; i < 200; ++i) {
    command.torque = GravityTorques(plant.config().arm, PlantTruth(plant).joint_angles());
    plant.Step(command);
  }
  const JointVector moved = (PlantTruth(plant).joint_angles() - Pose()).cwiseAbs();
  EXPECT_LT(moved[1], 1e-3);  // the shoulder carries most of the weight
  // The light roll joints pick up a small start-up kick (the fingers settling on their stops)
  // and keep it, with nothing to damp it: under 0.01 rad after a second.
  EXPECT_LT(moved.maxCoeff(), 1e-2);
}

TEST(PlantTest, UnsupportedArmFallsAndTorquesAreClippedToTheLimits) {
  Plant plant(Quiet(Pose()));
  ActuatorCommand command;
  command.torque = JointVector::Constant(1000.0);
  plant.Step(command);
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_DOUBLE_EQ(plant.sensors().joint_torques[i], plant.config().arm.joints[i].max_torque);
  }
  Plant limp(Quiet(Pose()));
  for (int i = 0; i < 100; ++i) limp.Step({});
  EXPECT_GT((PlantTruth(limp).joint_angles() - Pose()).norm(), 0.1);
}

TEST(PlantTest, ObjectsRestOnTheTable) {
  Plant plant(Quiet(JointVector::Zero()));
  PlantObjectSpec block{"red block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {"red", {200, 30, 30}}, {0.1, 0.2, 0.03}};
  PlantObjectSpec ball{"blue ball", PlantShape::kBall, {0.06, 0.06, 0.06}, 0.05, {"blue", {30, 30, 200}}, {0.0, -0.3, 0.1}};
  plant.AddObject(block);
  plant.AddObject(ball);
  for (int i = 0; i < 400; ++i) plant.Step({});
  const PlantTruth truth(plant);
  EXPECT_NEAR(truth.object(0).position.z(), 0.025, 2e-3);
  EXPECT_NEAR(truth.object(1).position.z(), 0.03, 2e-3);
  EXPECT_LT(truth.object(0).velocity.norm(), 1e-3);
  EXPECT_EQ(truth.object_spec(1).colour.name, "blue");
}

TEST(PlantTest, FingersCloseOnAnObjectAndSensePressure) {
  // Arm pointing down over a block, fingers around it.
  JointVector q;
  q << 0.0, 1.16, 0.0, 0.76, 0.0, 1.22, 0.0;  // grasp point near (0, 0, 0.035), approach −z
  Plant plant(Quiet(q));
  const Eigen::Vector3d grasp = PlantTruth(plant).grasp_point();
  plant.AddObject({"block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {"green", {0, 200, 0}},
                   {grasp.x(), grasp.y(), 0.025}});
  ActuatorCommand command;
  command.gripper_force = 8.0;
  for (int i = 0; i < 100; ++i) {
    command.torque = HoldTorques(plant, q);
    plant.Step(command);
  }
  // The soft contacts let each finger sink about a millimetre into the block.
  EXPECT_NEAR(plant.sensors().gripper_opening, 0.05, 3e-3);
  EXPECT_NEAR(plant.sensors().gripper_pressure, 8.0, 1.0);
  EXPECT_LT((PlantTruth(plant).object(0).position - Eigen::Vector3d(grasp.x(), grasp.y(), 0.025)).norm(), 5e-3);
  // Closing on nothing: fully shut, no pressure.
  Plant empty(Quiet(q));
  for (int i = 0; i < 100; ++i) {
    command.torque = HoldTorques(empty, q);
    empty.Step(command);
  }
  EXPECT_LT(empty.sensors().gripper_opening, 2e-3);
  EXPECT_EQ(empty.sensors().gripper_pressure, 0.0);
}

TEST(PlantTest, OpeningFingersStopAtTheGapAskedForAndCloseInToANarrowerOne) {
  JointVector q;
  q << 0.0, 1.16, 0.0, 0.76, 0.0, 1.22, 0.0;
  Plant plant(Quiet(q));
  const double widest = plant.config().arm.gripper.max_opening;
  ActuatorCommand command;
  command.gripper_force = -3.0;
  const auto hold_for = [&](double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kControlPeriodSeconds); ++i) {
      command.torque = HoldTorques(plant, q);
      plant.Step(command);
    }
  };
  // From fully open in to 6 cm, out to 8.5 cm, and with no gap asked for, fully open again.
  for (const double gap : {0.06, 0.085, std::numeric_limits<double>::infinity()}) {
    command.gripper_open_to = gap;
    hold_for(0.5);
    EXPECT_NEAR(PlantTruth(plant).gripper_opening(), std::min(gap, widest), 1e-3) << "asked for " << gap;
  }
  // Closed on nothing, then opened to 5 cm: the fingers come back out to it.
  command.gripper_force = 8.0;
  hold_for(0.5);
  ASSERT_LT(PlantTruth(plant).gripper_opening(), 0.002);
  command.gripper_force = -3.0;
  command.gripper_open_to = 0.05;
  hold_for(0.5);
  EXPECT_NEAR(PlantTruth(plant).gripper_opening(), 0.05, 1e-3);
}

//! The spells of `object` in the plant's contact log.
std::vector<PlantContact> ContactsOf(const Plant& plant, PlantObjectIndex object) {
  std::vector<PlantContact> spells;
  for (const PlantContact& spell : PlantTruth(plant).contacts()) {
    if (spell.object == object) spells.push_back(spell);
  }
  return spells;
}

TEST(PlantTest, TheTruthKnowsWhatTheFingersAndTheUsersHandTouchAndWhatNothingTouched) {
  JointVector q;
  q << 0.0, 1.16, 0.0, 0.76, 0.0, 1.22, 0.0;  // grasp point near (0, 0, 0.035), approach −z
  Plant plant(Quiet(q));
  const Eigen::Vector3d grasp = PlantTruth(plant).grasp_point();
  const PlantObjectIndex held = plant.AddObject(
      {"block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {"green", {0, 200, 0}}, {grasp.x(), grasp.y(), 0.025}});
  const PlantObjectIndex alone =
      plant.AddObject({"far block", PlantShape::kBlock, {0.04, 0.04, 0.04}, 0.1, {"red", {200, 0, 0}}, {0.2, -0.3, 0.02}});
  const Eigen::Vector3d start(0.1, 0.25, 0.03);
  const PlantObjectIndex ball =
      plant.AddObject({"ball", PlantShape::kBall, Eigen::Vector3d::Constant(0.06), 0.05, {"blue", {0, 0, 200}}, start});
  const Eigen::Vector3d over = HandBehindBall(plant.config().user, start, 0.03, 0.0);
  plant.user().MoveHand(over + Eigen::Vector3d(0, 0, 0.05), 1.0).Press(1.0, 0.5).Drag({{0.2, 0.25}}, 0.15);
  ActuatorCommand command;
  command.gripper_force = 8.0;
  for (int i = 0; i < 700; ++i) {
    command.torque = HoldTorques(plant, q);
    plant.Step(command);
  }
  ASSERT_GT(PlantTruth(plant).object(ball).position.x(), start.x() + 0.05) << "the user never moved the ball";
  const std::int64_t now = plant.sensors().tick;
  // Squeezed from the first steps on and still held: one unbroken spell of the fingers.
  const std::vector<PlantContact> grip = ContactsOf(plant, held);
  ASSERT_EQ(grip.size(), 1u);
  EXPECT_EQ(grip[0].part, ContactPart::kFinger);
  EXPECT_LT(grip[0].first_step, 100);
  EXPECT_EQ(grip[0].last_step, now);
  // The ball only ever felt the user's hand, and from the press on.
  const std::vector<PlantContact> pushed = ContactsOf(plant, ball);
  ASSERT_FALSE(pushed.empty());
  for (const PlantContact& spell : pushed) EXPECT_EQ(spell.part, ContactPart::kHand);
  EXPECT_GT(pushed.front().first_step, 200) << "touched before the hand came down";
  EXPECT_TRUE(ContactsOf(plant, alone).empty());
  EXPECT_EQ(ContactPartName(ContactPart::kFinger), "finger");
  EXPECT_EQ(ContactPartName(ContactPart::kArm), "arm");
  EXPECT_EQ(ContactPartName(ContactPart::kHand), "hand");
}

TEST(PlantTest, AnObjectFallingOnTheArmTouchesTheArm) {
  Plant plant(Quiet(Pose()));
  const Eigen::Vector3d head = PlantTruth(plant).head_pose().translation();
  const PlantObjectIndex ball = plant.AddObject(
      {"ball", PlantShape::kBall, Eigen::Vector3d::Constant(0.04), 0.02, {"red", {200, 0, 0}}, head + Eigen::Vector3d(0, 0, 0.15)});
  for (int i = 0; i < 200; ++i) plant.Step({HoldTorques(plant, Pose()), 0.0});
  const std::vector<PlantContact> spells = ContactsOf(plant, ball);
  ASSERT_FALSE(spells.empty()) << "the ball missed the arm";
  EXPECT_EQ(spells.front().part, ContactPart::kArm);
  EXPECT_GT(spells.front().first_step, 1) << "it was dropped from above";
}

std::vector<Proprioception> SensorStream(std::uint64_t seed) {
  PlantConfig config;
  config.seed = seed;
  config.initial_angles = Pose();
  Plant plant(config);
  plant.AddObject({"ball", PlantShape::kBall, {0.06, 0.06, 0.06}, 0.05, {}, {-0.1, 0.1, 0.2}});
  std::vector<Proprioception> stream;
  ActuatorCommand command;
  command.torque[0] = 0.5;
  for (int i = 0; i < 300; ++i) {
    plant.Step(command);
    stream.push_back(plant.sensors());
  }
  return stream;
}

TEST(PlantTest, SameSeedGivesTheSameSensorStream) {
  EXPECT_EQ(SensorStream(4), SensorStream(4));
  EXPECT_NE(SensorStream(4), SensorStream(5));
}

}  // namespace
}  // namespace simrip
