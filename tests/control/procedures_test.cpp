// SimRip — procedures against the plant. Targets are given as believed positions; success is
// judged on the plant's truth.
#include "control/procedures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/control/plant_loop.hpp"

namespace simrip {
namespace {

using testing::ReadyConfig;
using testing::RunProcedure;

const Eigen::Vector3d kBlockSize(0.05, 0.05, 0.05);

PlantObjectSpec Block(const Eigen::Vector3d& centre, double mass) {
  return {"blue block", PlantShape::kBlock, kBlockSize, mass, {"blue", {40, 60, 220}}, centre};
}

TEST(ProceduresTest, TouchBringsTheFingertipsOntoTheObjectsTop) {
  Plant plant(ReadyConfig());
  const Eigen::Vector3d centre(-0.15, 0.2, 0.025);
  plant.AddObject(Block(centre, 0.1));
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector3d top = centre + Eigen::Vector3d(0, 0, 0.025);
  auto touch = skills.Touch(top);
  const PlantTruth truth(plant);
  double closest = 1.0;  // the fingertips' nearest approach to the top; the touch ends looking at it
  for (int i = 0; i < 4000 && !touch->done(); ++i) {
    plant.Step(touch->Tick(plant.sensors()));
    const Eigen::Vector3d tips = truth.grasp_point() + truth.head_pose().linear().col(2) * 0.03;
    closest = std::min(closest, (tips - top).norm());
  }
  ASSERT_TRUE(touch->done());
  ASSERT_TRUE(touch->outcome()->ok()) << touch->outcome()->reason;
  std::printf("touch error %.4f m\n", closest);
  EXPECT_LT(closest, 0.01);
  ASSERT_FALSE(truth.contacts().empty());
  EXPECT_EQ(truth.contacts().front().part, ContactPart::kFinger);
}

TEST(ProceduresTest, LookAtAndPointAtAimTheCameraAndTheGripper) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector3d point(0.2, -0.3, 0.0);
  auto look = skills.LookAt(point);
  ASSERT_TRUE(RunProcedure(plant, *look).ok());
  const PlantTruth truth(plant);
  const Eigen::Isometry3d X_WC = truth.camera_pose();
  EXPECT_GT(X_WC.linear().col(2).dot((point - X_WC.translation()).normalized()), std::cos(0.03));
  auto aim = skills.PointAt(point);
  const ProcedureOutcome pointed = RunProcedure(plant, *aim);
  ASSERT_TRUE(pointed.ok()) << pointed.reason;
  const Eigen::Vector3d along = truth.head_pose().linear().col(2);
  EXPECT_GT(along.dot((point - truth.grasp_point()).normalized()), std::cos(0.03));
}

TEST(ProceduresTest, OutOfReachTargetsFailWithAReason) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  auto touch = skills.Touch({0.4, 0.5, 0.02});
  const ProcedureOutcome outcome = RunProcedure(plant, *touch);
  EXPECT_FALSE(outcome.ok());
  EXPECT_NE(outcome.reason.find("out of reach"), std::string::npos) << outcome.reason;
}

TEST(ProceduresTest, GraspLiftPutAndReleaseMoveTheObject) {
  Plant plant(ReadyConfig());
  const Eigen::Vector3d centre(-0.2, -0.15, 0.025);
  const PlantObjectIndex block = plant.AddObject(Block(centre, 0.15));
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const PlantTruth truth(plant);

  auto grasp = skills.Grasp(centre, kBlockSize);
  ProcedureOutcome outcome = RunProcedure(plant, *grasp);
  ASSERT_TRUE(outcome.ok()) << outcome.reason;
  const double grip_to_object = truth.grasp_point().z() - truth.object(block).position.z();

  auto lift = skills.Lift(0.1);
  outcome = RunProcedure(plant, *lift);
  ASSERT_TRUE(outcome.ok()) << outcome.reason;
  EXPECT_GT(truth.object(block).position.z(), centre.z() + 0.09);  // it rose with the gripper
  EXPECT_NEAR(truth.grasp_point().z() - truth.object(block).position.z(), grip_to_object, 0.005);

  const Eigen::Vector3d place(-0.1, 0.15, 0.025);
  auto put = skills.Put(place);
  outcome = RunProcedure(plant, *put);
  ASSERT_TRUE(outcome.ok()) << outcome.reason;
  for (int i = 0; i < 100; ++i) plant.Step(controller.Tick(plant.sensors()));
  const double error = (truth.object(block).position - place).norm();
  std::printf("put error %.4f m\n", error);
  EXPECT_LT(error, 0.02);
  EXPECT_FALSE(skills.holding().has_value());
}

//! A 0.3 kg block at `centre`, grasped from the ready pose.
class GraspedBlockTest : public ::testing::Test {
 protected:
  static constexpr double kMass = 0.3;
  const Eigen::Vector3d centre{-0.18, 0.12, 0.025};
  void SetUp() override { ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(centre, kBlockSize)).ok()); }

  Plant plant{ReadyConfig()};
  const PlantObjectIndex block = plant.AddObject(Block(centre, kMass));
  ArmController controller{plant.config().arm, plant.sensors()};
  Skills skills{controller};
  const PlantTruth truth{plant};
};

TEST_F(GraspedBlockTest, ALiftHoldsTheObjectItsHeightAboveTheTableOverWhereItWasPickedUp) {
  const auto bottom = [&] { return truth.object(block).position.z() - kBlockSize.z() / 2.0; };
  auto lift = skills.Lift(0.1);
  ASSERT_TRUE(RunProcedure(plant, *lift).ok());
  EXPECT_NEAR(bottom(), 0.1, 0.01);
  auto again = skills.Lift(0.1);
  ASSERT_TRUE(RunProcedure(plant, *again).ok());
  EXPECT_NEAR(bottom(), 0.1, 0.01) << "a second lift leaves it where it is";
  // A look from a vantage leaves the block high, out over the table, the fingers pointing
  // anywhere; a lift brings it back over its place at its height, fingers down.
  auto look = skills.LookAt({-0.1, -0.15, 0.0});
  ASSERT_TRUE(RunProcedure(plant, *look).ok());
  ASSERT_GT(bottom(), 0.2);
  auto after_look = skills.Lift(0.15);
  const ProcedureOutcome lifted = RunProcedure(plant, *after_look);
  ASSERT_TRUE(lifted.ok()) << lifted.reason;
  EXPECT_NEAR(bottom(), 0.15, 0.01);
  EXPECT_LT((truth.object(block).position - centre).head<2>().norm(), 0.015);
  EXPECT_LT(ForwardKinematics(plant.config().arm, truth.joint_angles()).approach().z(), -0.99);
}

TEST_F(GraspedBlockTest, AReleaseHighUpLetsGoWithoutTryingToRiseFurther) {
  // After a look the hand is at a vantage, 0.4 m up and near the edge of the reach: backing
  // off 5 cm higher had no solution, and every such release failed though the fingers opened.
  auto look = skills.LookAt({-0.1, -0.15, 0.0});
  ASSERT_TRUE(RunProcedure(plant, *look).ok());
  ASSERT_GT(truth.object(block).position.z(), 0.2);
  auto release = skills.Release();
  const ProcedureOutcome released = RunProcedure(plant, *release);
  EXPECT_TRUE(released.ok()) << released.reason;
  EXPECT_FALSE(skills.holding().has_value());
  for (int i = 0; i < 200; ++i) plant.Step(controller.Tick(plant.sensors()));
  EXPECT_LT(truth.object(block).position.z(), 0.06) << "let go, it fell to the table";
}

TEST(ProceduresTest, APutStraightAfterAGraspRisesFirstAndBrushesNoTokenOnTheWay) {
  // Seeded: a block, a place 16-22 cm away across the area the arm grasps in, and a token of
  // 3-6 cm midway between them. The put carries the block there without a lift before it.
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Plant plant(ReadyConfig());
    const Eigen::Vector3d from(-0.24 + 0.04 * unit(random), -0.12 + 0.06 * unit(random), 0.025);
    const double turn = 0.6 * (unit(random) - 0.5), reach = 0.16 + 0.06 * unit(random);
    const Eigen::Vector3d place = from + reach * Eigen::Vector3d(std::sin(turn), std::cos(turn), 0.0);
    const double height = 0.03 + 0.03 * unit(random);
    const Eigen::Vector3d middle = (from + place) / 2.0 + Eigen::Vector3d(0, 0, height / 2.0 - 0.025);
    const PlantObjectIndex block = plant.AddObject(Block(from, 0.1));
    const PlantObjectIndex token = plant.AddObject(
        {"red block", PlantShape::kBlock, Eigen::Vector3d::Constant(height), 0.1, {"red", {200, 30, 30}}, middle});
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    const PlantTruth truth(plant);
    ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(from, kBlockSize)).ok()) << "trial " << trial;
    const ProcedureOutcome put = RunProcedure(plant, *skills.Put(place));
    EXPECT_TRUE(put.ok()) << "trial " << trial << ": " << put.reason;
    for (const PlantContact& contact : truth.contacts()) {
      EXPECT_NE(contact.object, token) << "trial " << trial << ": the " << ContactPartName(contact.part)
                                       << " struck the token on the way, step " << contact.first_step;
    }
    EXPECT_LT((truth.object(token).position - middle).norm(), 0.002) << "trial " << trial;
    EXPECT_LT((truth.object(block).position - place).norm(), 0.02) << "trial " << trial;
  }
}

//! Grasps a block and puts it down where it is believed to sink `too_low` below its true
//! resting height: as if it slipped that far down in the fingers while carried.
ProcedureOutcome PutBelievedTooLow(double too_low, Eigen::Vector3d& landed) {
  Plant plant(ReadyConfig());
  const Eigen::Vector3d centre(-0.2, -0.15, 0.025);
  const PlantObjectIndex block = plant.AddObject(Block(centre, 0.15));
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  auto grasp = skills.Grasp(centre, kBlockSize);
  EXPECT_TRUE(RunProcedure(plant, *grasp).ok());
  auto put = skills.Put(Eigen::Vector3d(-0.1, 0.1, 0.025 - too_low));
  const ProcedureOutcome outcome = RunProcedure(plant, *put);
  landed = PlantTruth(plant).object(block).position;
  return outcome;
}

TEST(ProceduresTest, AHeldObjectThatLandsShortOfItsPlaceIsPutDownThere) {
  // Before, the lowering waited for the arm to reach the goal the table held it from, and the
  // put failed ("did not settle") with the object still in the fingers.
  Eigen::Vector3d landed;
  const ProcedureOutcome outcome = PutBelievedTooLow(0.02, landed);
  ASSERT_TRUE(outcome.ok()) << outcome.reason;
  EXPECT_NEAR(landed.z(), 0.025, 0.003);  // resting on the table, out of the fingers
  EXPECT_LT((landed - Eigen::Vector3d(-0.1, 0.1, 0.025)).head<2>().norm(), 0.03);
}

TEST(ProceduresTest, AWeighFromAVantageWithTheWristWoundStillReachesItsHover) {
  // The pose a soak's look left the arm in (seed 3 before its tenth command): its rolls wound
  // (1.61, 1.14 and -1.30 rad). Tracked along the straight line down to the hover over a 3 cm
  // ball, the wrist's rolls wound on to 2.8 rad and the hand stopped 2.8 cm short ("hover: did
  // not settle"); the move now goes in joint space to the solve's pose.
  PlantConfig config = ReadyConfig(3);
  config.initial_angles << -1.2952, 0.1833, 1.6133, 1.7039, 1.1395, -0.4681, -1.2956;
  Plant plant(config);
  const Eigen::Vector3d centre(-0.0547, -0.2046, 0.0155);
  plant.AddObject({"red ball", PlantShape::kBall, Eigen::Vector3d::Constant(0.031), 0.29, {"red", {200, 30, 30}}, centre});
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const ProcedureOutcome weigh = RunProcedure(plant, *skills.Weigh(centre, Eigen::Vector3d::Constant(0.031)), 30.0);
  ASSERT_TRUE(weigh.ok()) << weigh.reason;
  EXPECT_NEAR(weigh.value, 0.29, 0.05);
}

TEST(ProceduresTest, GraspingNothingFails) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  auto grasp = skills.Grasp({-0.2, 0.0, 0.025}, kBlockSize);
  const ProcedureOutcome outcome = RunProcedure(plant, *grasp);
  EXPECT_FALSE(outcome.ok());
  EXPECT_NE(outcome.reason.find("closed on nothing"), std::string::npos) << outcome.reason;
}

ProcedureOutcome WeighOnce(std::uint64_t seed, double mass) {
  Plant plant(ReadyConfig(seed));
  const Eigen::Vector3d centre(-0.15, 0.1, 0.025);
  plant.AddObject(Block(centre, mass));
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  auto weigh = skills.Weigh(centre, kBlockSize);
  return RunProcedure(plant, *weigh, 30.0);
}

TEST(ProceduresTest, WeighTellsADoubleMassBlockFromItsLookAlike) {
  // 20 seeds; each seed also changes the sensor noise. The spread is per torque sample.
  int told = 0;
  const int seeds = 20;
  for (int seed = 1; seed <= seeds; ++seed) {
    const ProcedureOutcome light = WeighOnce(seed, 0.1);
    const ProcedureOutcome heavy = WeighOnce(seed + 1000, 0.2);
    ASSERT_TRUE(light.ok()) << light.reason;
    ASSERT_TRUE(heavy.ok()) << heavy.reason;
    std::printf("seed %d: light %.4f ± %.4f kg, heavy %.4f ± %.4f kg\n", seed, light.value, light.spread, heavy.value,
                heavy.spread);
    told += heavy.value > light.value;
  }
  EXPECT_GE(told, seeds * 95 / 100);
}

TEST(ProceduresTest, SameSeedGivesIdenticalSensorStreams) {
  auto stream = [](std::uint64_t seed) {
    Plant plant(ReadyConfig(seed));
    const Eigen::Vector3d centre(-0.2, -0.15, 0.025);
    plant.AddObject(Block(centre, 0.1));
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    auto grasp = skills.Grasp(centre, kBlockSize);
    std::vector<Proprioception> sensed;
    for (int i = 0; i < 800; ++i) {
      plant.Step(grasp->Tick(plant.sensors()));
      sensed.push_back(plant.sensors());
    }
    return sensed;
  };
  EXPECT_EQ(stream(3), stream(3));
  EXPECT_NE(stream(3), stream(4));
}

}  // namespace
}  // namespace simrip
