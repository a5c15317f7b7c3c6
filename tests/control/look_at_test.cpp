// SimRip — look_at against the plant (issue 16, "looks that see"): a table point is seen from
// above, the camera high and its axis near vertical, whatever pose a touch left the arm in,
// and the arm never dips toward the table on the way. Judged on the plant's truth.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "control/procedures.hpp"
#include "plant/head_camera.hpp"
#include "render/camera.hpp"
#include "robot/vantage.hpp"
#include "tests/control/plant_loop.hpp"

namespace simrip {
namespace {

using testing::ReadyConfig;
using testing::RunProcedure;

//! What a look left the camera seeing, and how low the arm came on the way.
struct Look {
  ProcedureOutcome outcome;
  double off_vertical = 0.0;  //!< radians between the optical axis and straight down
  double camera_height = 0.0;
  bool in_image = false;      //!< the target projects inside the head camera's image
  double lowest = 0.0;        //!< the arm's LowestPoint over the look, in truth
  double start_lowest = 0.0;  //!< the same where the look began
};

//! Where the camera is now and whether `point` is in its image, into `look`.
void MeasureView(const Plant& plant, const Eigen::Vector3d& point, Look& look) {
  const ArmModel& arm = plant.config().arm;
  const PlantTruth truth(plant);
  const render::Camera camera{render::IntrinsicsFromHorizontalFov(HeadCameraConfig{}.width, HeadCameraConfig{}.height,
                                                                  arm.camera.horizontal_fov),
                              truth.camera_pose()};
  look.off_vertical = std::acos(std::clamp(-camera.X_WC.linear().col(2).z(), -1.0, 1.0));
  look.camera_height = camera.X_WC.translation().z();
  const auto uv = render::Project(camera, point);
  look.in_image = uv && uv->x() >= 0 && uv->y() >= 0 && uv->x() < camera.intrinsics.width &&
                  uv->y() < camera.intrinsics.height;
}

Look RunLook(Plant& plant, Skills& skills, const Eigen::Vector3d& point) {
  const ArmModel& arm = plant.config().arm;
  const PlantTruth truth(plant);
  Look look;
  look.start_lowest = look.lowest = LowestPoint(arm, truth.joint_angles());
  auto procedure = skills.LookAt(point);
  for (int i = 0; i < 2000 && !procedure->done(); ++i) {
    plant.Step(procedure->Tick(plant.sensors()));
    look.lowest = std::min(look.lowest, LowestPoint(arm, truth.joint_angles()));
  }
  look.outcome = procedure->outcome().value_or(ProcedureOutcome{ProcedureStatus::kFailed, "timed out"});
  MeasureView(plant, point, look);
  return look;
}

//! Everything the issue asks of a look at a table point within reach; prints what fell short.
bool SeesFromAbove(const Eigen::Vector3d& point, const Look& look, double clearance) {
  const bool good = look.outcome.ok() && look.in_image && look.off_vertical <= M_PI / 4 && look.camera_height >= 0.3 &&
                    look.lowest >= std::min(clearance, look.start_lowest) - 0.01;
  if (!good) {
    std::printf("look at (%.3f, %.3f, %.3f): %s%s, %.1f deg off vertical, camera %.3f m high, %s, lowest %.3f m "
                "(from %.3f m)\n",
                point.x(), point.y(), point.z(), look.outcome.ok() ? "succeeded" : "failed: ",
                look.outcome.reason.c_str(), look.off_vertical * 180 / M_PI, look.camera_height,
                look.in_image ? "in the image" : "NOT in the image", look.lowest, look.start_lowest);
  }
  return good;
}

PlantObjectSpec Token(const Eigen::Vector3d& at) {
  return {"token", PlantShape::kBlock, Eigen::Vector3d::Constant(0.045), 0.08, {"blue", {40, 60, 220}},
          at + Eigen::Vector3d(0, 0, 0.0225)};
}

TEST(LookAtTest, TouchWeighPutAndReleaseEndSeeingWhereTheyActedFromAbove) {
  Plant plant(ReadyConfig());
  const Eigen::Vector3d at(-0.2, 0.1, 0.0);
  plant.AddObject(Token(at));
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector3d size = Eigen::Vector3d::Constant(0.045);
  const auto seen_from_above = [&](const char* act, const Eigen::Vector3d& point) {
    Look look;
    MeasureView(plant, point, look);
    EXPECT_TRUE(look.in_image) << act;
    EXPECT_LE(look.off_vertical, M_PI / 4) << act;
    EXPECT_GE(look.camera_height, 0.3) << act;
  };
  const Eigen::Vector3d centre = at + Eigen::Vector3d(0, 0, 0.0225);
  auto touch = skills.Touch(at + Eigen::Vector3d(0, 0, 0.045));
  ASSERT_TRUE(RunProcedure(plant, *touch).ok());
  seen_from_above("touch", at + Eigen::Vector3d(0, 0, 0.045));
  auto weigh = skills.Weigh(centre, size);
  ASSERT_TRUE(RunProcedure(plant, *weigh, 30.0).ok());
  seen_from_above("weigh", centre);
  const Eigen::Vector3d place(-0.1, -0.1, 0.0225);
  auto grasp = skills.Grasp(centre, size);
  ASSERT_TRUE(RunProcedure(plant, *grasp).ok());
  auto put = skills.Put(place);
  ASSERT_TRUE(RunProcedure(plant, *put).ok());
  seen_from_above("put", place);
  auto regrasp = skills.Grasp(place, size);
  ASSERT_TRUE(RunProcedure(plant, *regrasp).ok());
  auto release = skills.Release();
  ASSERT_TRUE(RunProcedure(plant, *release).ok());
  seen_from_above("release", Eigen::Vector3d(place.x(), place.y(), 0.0));
}

TEST(LookAtTest, ATouchThatFeltNothingStillEndsLookingWhereItReached) {
  // The believed token is not there: the touch fails, and the robot looks where it was believed.
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector3d top(-0.2, 0.1, 0.045);
  auto touch = skills.Touch(top);
  const ProcedureOutcome outcome = RunProcedure(plant, *touch);
  EXPECT_FALSE(outcome.ok());
  EXPECT_NE(outcome.reason.find("felt nothing"), std::string::npos) << outcome.reason;
  Look look;
  MeasureView(plant, top, look);
  EXPECT_TRUE(look.in_image);
  EXPECT_LE(look.off_vertical, M_PI / 4);
  EXPECT_GE(look.camera_height, 0.3);
}

TEST(LookAtTest, AfterATouchAtOneEndOfTheTableTheOtherEndIsSeenFromAbove) {
  struct Case {
    Eigen::Vector3d touched, looked_at;
  };
  // The brief's case, then the issue's: the front row's right end, then the back row's left.
  for (const Case& c : {Case{{-0.1, -0.2, 0.0}, {-0.3, 0.2, 0.0225}}, Case{{-0.2, -0.24, 0.0}, {0.0, 0.24, 0.0225}}}) {
    Plant plant(ReadyConfig());
    plant.AddObject(Token(c.touched));
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    auto touch = skills.Touch(c.touched + Eigen::Vector3d(0, 0, 0.045));
    const ProcedureOutcome touched = RunProcedure(plant, *touch);
    ASSERT_TRUE(touched.ok()) << touched.reason;
    const double head_after_touch = PlantTruth(plant).camera_pose().translation().z();
    const Look look = RunLook(plant, skills, c.looked_at);
    std::printf("touch left the camera %.3f m high; the look: %.1f deg off vertical, camera %.3f m high\n",
                head_after_touch, look.off_vertical * 180 / M_PI, look.camera_height);
    EXPECT_TRUE(SeesFromAbove(c.looked_at, look, SkillOptions{}.look_clearance));
  }
}

TEST(LookAtTest, EveryTablePointWithinReachIsSeenFromAbove) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> x(-0.35, 0.0), y(-0.3, 0.3);
  std::uniform_real_distribution<double> touch_x(-0.3, -0.1), touch_y(-0.2, 0.2);  // where a straight-down touch reaches
  int seen = 0;
  const int looks = 20;
  const double tip = plant.config().arm.gripper.finger_size.z() / 2.0;
  for (int i = 0; i < looks; ++i) {
    // Each look starts low, the fingertips just over another point, as a touch leaves them
    // (reached by way of the ready pose, where touches start).
    const Eigen::Vector3d touched(touch_x(rng), touch_y(rng), 0.06);
    controller.MoveJoints(testing::ReadyPose(), 2.0);
    testing::RunController(plant, controller, 2.5);
    ASSERT_TRUE(controller.MoveTo({touched, Eigen::Vector3d(0, 0, -1), {}, tip}, 2.0).ok()) << touched.transpose();
    testing::RunController(plant, controller, 2.5);
    const Eigen::Vector3d point(x(rng), y(rng), 0.0225);
    seen += SeesFromAbove(point, RunLook(plant, skills, point), SkillOptions{}.look_clearance);
  }
  std::printf("%d of %d looks saw the point from above\n", seen, looks);
  EXPECT_EQ(seen, looks);
}

TEST(LookAtTest, AWayToTheVantageThatWouldDipIsTakenByRisingFirst) {
  // Leaning far out, the forearm rolled over and the grasp point 6 cm above the table: the
  // straight joint path to the vantage over this point swings the head into the table.
  PlantConfig config = ReadyConfig();
  config.initial_angles << 0.643, 1.395, 0.985, 1.641, 0.733, 0.607, 1.351;
  const Eigen::Vector3d point(-0.005, 0.186, 0.0225);
  const ArmModel& arm = config.arm;
  SkillOptions options;
  options.vantage.turn_off_vertical = 0.0;  // never a turn alone: the way is to a vantage
  ASSERT_FALSE(JointPathClear(arm, config.initial_angles, SolveVantage(arm, point, config.initial_angles, options.vantage).ik.q,
                              options.look_clearance));
  Plant plant(config);
  ArmController controller(arm, plant.sensors());
  Skills skills(controller, options);
  EXPECT_TRUE(SeesFromAbove(point, RunLook(plant, skills, point), SkillOptions{}.look_clearance));
}

TEST(LookAtTest, AFaceAcrossTheTableIsLookedAtByTurningTheHead) {
  Plant plant(ReadyConfig());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector3d face(0.75, 0.1, 0.45);
  const IkResult turned = SolveLookAt(plant.config().arm, face, controller.joint_target());
  const Look look = RunLook(plant, skills, face);
  ASSERT_TRUE(look.outcome.ok()) << look.outcome.reason;
  EXPECT_TRUE(look.in_image);
  EXPECT_LT((controller.joint_target() - turned.q).norm(), 1e-9) << "the head should only turn";
}

TEST(LookAtTest, AHeavyHeldTokenDoesNotSagTheLook) {
  // The controller is never told a held token's weight: it learns it from its joint torques,
  // moving as well as still. Unlearnt, a 0.4 kg ball sagged the wrist 0.3 rad and the look
  // never came within 0.03 rad; learnt only while still, a look straight after the grasp
  // (the token still resting on the table as the move began) sagged it 0.47 rad on the way.
  std::mt19937_64 rng(1616);
  std::uniform_real_distribution<double> x(-0.3, -0.05), y(-0.2, 0.2), kg(0.3, 0.5);
  for (int i = 0; i < 4; ++i) {
    Plant plant(ReadyConfig());
    const bool ball = i % 2 == 0, lifted_first = i >= 2;
    const double size = ball ? 0.037 : 0.045;
    const Eigen::Vector3d centre(x(rng), y(rng), size / 2.0);
    const double mass = kg(rng);
    plant.AddObject({"token", ball ? PlantShape::kBall : PlantShape::kBlock, Eigen::Vector3d::Constant(size), mass,
                     {"yellow", {220, 200, 40}}, centre});
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(centre, Eigen::Vector3d::Constant(size))).ok());
    if (lifted_first) {
      ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.1)).ok());
    }
    const std::string trial = std::to_string(mass) + " kg " + (ball ? "ball" : "block") + (lifted_first ? " lifted" : "");
    const Eigen::Vector3d point(x(rng), y(rng), 0.0225);
    auto procedure = skills.LookAt(point);
    double worst_lag = 0.0;  // rad: the farthest any joint fell behind its target
    for (int tick = 0; tick < 2000 && !procedure->done(); ++tick) {
      plant.Step(procedure->Tick(plant.sensors()));
      worst_lag = std::max(worst_lag, (controller.joint_target() - PlantTruth(plant).joint_angles()).cwiseAbs().maxCoeff());
    }
    ASSERT_TRUE(procedure->done()) << trial;
    EXPECT_TRUE(procedure->outcome()->ok()) << trial << ": " << procedure->outcome()->reason;
    EXPECT_LT(worst_lag, 0.1) << trial;
    Look look;
    MeasureView(plant, point, look);
    EXPECT_TRUE(look.in_image) << trial;
    EXPECT_NEAR(controller.payload().kg, mass, 0.05 * mass) << trial;
  }
}

TEST(LookAtTest, ALookFromTheTableRisesBeforeItSwingsOverTheTokens) {
  // Seeded: a token grasped on the table (the hand among the tokens), a neighbour 10-14 cm
  // from it toward the look's target 20-28 cm away. Moving straight to the vantage, the
  // fingers and the held token swept low across the neighbour (a soak's look after a grasp).
  std::mt19937_64 rng(1717);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector3d held(-0.05 + 0.04 * unit(rng), -0.05 + 0.1 * unit(rng), 0.0275);
    const double heading = (100.0 + 160.0 * unit(rng)) * M_PI / 180.0;  // toward the robot's side
    const Eigen::Vector3d toward(std::cos(heading), std::sin(heading), 0.0);
    const Eigen::Vector3d neighbour = held + (0.10 + 0.04 * unit(rng)) * toward;
    const Eigen::Vector3d target = held + (0.20 + 0.08 * unit(rng)) * toward;
    const PlantObjectIndex held_index = plant.AddObject(
        {"held", PlantShape::kBlock, Eigen::Vector3d::Constant(0.055), 0.3, {"green", {30, 170, 50}}, held});
    plant.AddObject({"neighbour", PlantShape::kBlock, Eigen::Vector3d::Constant(0.055), 0.2, {"purple", {140, 40, 170}},
                     neighbour});
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    const PlantTruth truth(plant);
    ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(held, Eigen::Vector3d::Constant(0.055))).ok()) << "trial " << trial;
    const std::size_t before = truth.contacts().size();
    const ProcedureOutcome look = RunProcedure(plant, *skills.LookAt(target));
    EXPECT_TRUE(look.ok()) << "trial " << trial << ": " << look.reason;
    for (std::size_t i = before; i < truth.contacts().size(); ++i) {
      const PlantContact& contact = truth.contacts()[i];
      EXPECT_EQ(contact.object, held_index) << "trial " << trial << ": the " << ContactPartName(contact.part)
                                            << " struck the neighbour at step " << contact.first_step;
    }
  }
}

TEST(LookAtTest, TheLookAfterATouchKeepsAboveATallerNeighbour) {
  // A soak's touch of a 3 cm block with a 5.5 cm one 2 cm beyond it: the look back's joint
  // path, clear of the table by the 5 cm of look_clearance, swept the fingers across the
  // neighbour's top edge. Told the highest top around, the look keeps above it. Seeded
  // neighbours all round the touched block, 2 to 3 cm from it.
  std::mt19937_64 rng(2512);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector3d touched(-0.20 + 0.08 * unit(rng), -0.2 + 0.4 * unit(rng), 0.015);
    const double heading = trial == 0 ? std::atan2(0.0307, 0.0649) : 2.0 * M_PI * unit(rng);
    const double apart = 0.015 + 0.0275 + 0.02 + 0.01 * unit(rng);
    const Eigen::Vector3d neighbour =
        Eigen::Vector3d(touched.x(), touched.y(), 0.0275) + apart * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    plant.AddObject({"touched", PlantShape::kBlock, Eigen::Vector3d::Constant(0.03), 0.17, {"red", {200, 30, 30}}, touched});
    const PlantObjectIndex tall = plant.AddObject(
        {"neighbour", PlantShape::kBlock, Eigen::Vector3d::Constant(0.055), 0.24, {"purple", {140, 40, 170}}, neighbour});
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    skills.KnowSurroundings({Standing{Footprint{neighbour.head<2>(), {0.055, 0.055}}, 0.055}});
    const PlantTruth truth(plant);
    const ProcedureOutcome touch = RunProcedure(plant, *skills.Touch(touched + Eigen::Vector3d(0, 0, 0.015)));
    EXPECT_TRUE(touch.ok()) << "trial " << trial << ": " << touch.reason;
    for (const PlantContact& contact : truth.contacts()) {
      EXPECT_NE(contact.object, tall) << "trial " << trial << ": the " << ContactPartName(contact.part)
                                      << " struck the neighbour at step " << contact.first_step;
    }
  }
}

}  // namespace
}  // namespace simrip
