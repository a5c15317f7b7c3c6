// SimRip — vantages: a table point seen from above, within reach and limits, the arm above the
// table; turning only where no vantage is in reach; joint paths that dip into the table caught.
#include "robot/vantage.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

//! Radians between the optical axis and straight down.
double OffVertical(const ArmFrames& f) { return std::acos(std::clamp(-f.gaze().z(), -1.0, 1.0)); }

//! Gripper pointing down with the fingertips `tip_height` over (x, y): where a touch leaves the arm.
JointVector TouchPose(const ArmModel& arm, double x, double y, double tip_height) {
  const ReachTarget tips{{x, y, tip_height}, Eigen::Vector3d(0, 0, -1), std::nullopt, arm.gripper.finger_size.z() / 2};
  const IkResult r = SolveReach(arm, tips, JointVector::Zero());
  EXPECT_TRUE(r.ok());
  return r.q;
}

TEST(VantageTest, TablePointsWithinReachAreSeenFromAbove) {
  const ArmModel arm = ArmModel::Ripley();
  const JointVector seeds[] = {TouchPose(arm, -0.1, -0.2, 0.05), TouchPose(arm, -0.2, 0.0, 0.25)};
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> x(-0.35, 0.0), y(-0.3, 0.3);
  int seen = 0;
  const int trials = 24;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Vector3d point(x(rng), y(rng), 0.0225);
    const Vantage v = SolveVantage(arm, point, seeds[trial % 2]);
    const ArmFrames f = ForwardKinematics(arm, v.ik.q);
    const Eigen::Vector3d eye = f.X_WC.translation();
    const double off = OffVertical(f);
    const double lowest = LowestPoint(arm, v.ik.q);
    const double through = std::acos(std::clamp(f.gaze().dot((point - eye).normalized()), -1.0, 1.0));
    const bool good = v.from_above && v.ik.ok() && off <= M_PI / 4 && eye.z() >= 0.3 && through < 0.01 &&
                      lowest >= 0.03 && arm.WithinLimits(v.ik.q);
    seen += good;
    if (!good) {
      std::printf("(%.3f, %.3f): from above %d, %.1f deg off vertical, camera at %.3f m, gaze %.3f rad off the "
                  "point, lowest %.3f m\n",
                  point.x(), point.y(), v.from_above, off * 180 / M_PI, eye.z(), through, lowest);
    }
  }
  std::printf("%d of %d table points seen from above\n", seen, trials);
  EXPECT_EQ(seen, trials);
}

TEST(VantageTest, OverTheWholeWorkspaceTheCameraLooksOutwardFromNearTheArmsPlane) {
  // From seeded seeds, seeded points: a turn that left the camera off to one side of the arm,
  // or beyond the point looking back at the base, would have the arm's links in the view.
  const ArmModel arm = ArmModel::Ripley();
  const VantageOptions options;
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> x(kWorkspaceXMin, kWorkspaceXMax), y(-kWorkspaceHalfY, kWorkspaceHalfY);
  const auto out_from_base = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p.x() - arm.base.x(), p.y() - arm.base.y(), 0.0).normalized();
  };
  for (int trial = 0; trial < 40; ++trial) {
    const JointVector seed = TouchPose(arm, x(rng), y(rng), 0.1);
    const Eigen::Vector3d point(x(rng), y(rng), 0.0225);
    const Vantage v = SolveVantage(arm, point, seed);
    ASSERT_TRUE(v.from_above && v.ik.ok()) << point.transpose();
    const ArmFrames f = ForwardKinematics(arm, v.ik.q);
    const Eigen::Vector3d eye = f.X_WC.translation(), out = out_from_base(point);
    EXPECT_LE(OffVertical(f), options.turn_off_vertical + 1e-6) << point.transpose();
    EXPECT_GE(out_from_base(eye).dot(out), std::cos(options.turn_round_most) - 1e-6) << point.transpose();
    EXPECT_GE(f.gaze().dot(out), -std::sin(options.turn_back_most) - 1e-6) << point.transpose();
  }
}

TEST(VantageTest, AfterAnyReachTheArmLooksWithItsBaseFacingTheTableAndItsElbowUp) {
  // Seeded: a chain of reaches (hovers 5 to 25 cm up, the fingers turned at random) and looks
  // over the whole workspace, each solved from where the last left the arm, as a session's
  // commands do. A vantage leant back over the base, or with the elbow down, is reached from a
  // comfortable pose only by swinging the arm round behind the post: from the pose a put at
  // (0.10, 0.38) left, the look's joint path had swept the head to 5 cm off the table.
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> x(kWorkspaceXMin, kWorkspaceXMax), y(-kWorkspaceHalfY, kWorkspaceHalfY);
  std::uniform_real_distribution<double> turn(0.0, M_PI);
  JointVector q = TouchPose(arm, -0.15, 0.0, 0.2);
  int looks = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d point(x(random), y(random), 0.0);
    const double a = turn(random);
    const ReachTarget hover{point + Eigen::Vector3d(0, 0, 0.05 + 0.1 * (i % 3)), Eigen::Vector3d(0, 0, -1),
                            Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)};
    const IkResult reach = SolveReach(arm, hover, q);
    if (!reach.ok()) continue;
    const Vantage vantage = SolveVantage(arm, point, reach.q);
    ++looks;
    EXPECT_TRUE(Comfortable(arm, vantage.ik.q)) << "at (" << point.x() << ", " << point.y() << "): base " << vantage.ik.q[0]
                                                << " rad, elbow " << vantage.ik.q[3] << " rad";
    q = vantage.ik.q;
  }
  EXPECT_GT(looks, 300);
}

TEST(VantageTest, TheLookAfterAPutInTheFarCornerIsAComfortableOne) {
  // The pose a soak's put at (0.10, 0.38) left the arm in, its fingers 10 cm up.
  const ArmModel arm = ArmModel::Ripley();
  JointVector after_put;
  after_put << 1.0518, 1.2190, -1.2811, 1.1945, -2.0069, -1.4464, 1.5073;
  const Vantage vantage = SolveVantage(arm, {0.099, 0.381, 0.017}, after_put);
  ASSERT_TRUE(vantage.ik.ok());
  EXPECT_TRUE(vantage.from_above);
  EXPECT_TRUE(Comfortable(arm, vantage.ik.q)) << "base " << vantage.ik.q[0] << " rad, elbow " << vantage.ik.q[3] << " rad";
}

TEST(VantageTest, TheSameQuestionGetsTheSameAnswer) {
  const ArmModel arm = ArmModel::Ripley();
  const JointVector seed = TouchPose(arm, -0.1, -0.2, 0.05);
  const Vantage a = SolveVantage(arm, {-0.3, 0.2, 0.0}, seed);
  const Vantage b = SolveVantage(arm, {-0.3, 0.2, 0.0}, seed);
  EXPECT_EQ(a.ik.q, b.ik.q);
}

TEST(VantageTest, FarPointsAreLookedAtByTurningOnly) {
  const ArmModel arm = ArmModel::Ripley();
  const Eigen::Vector3d point(1.0, -0.8, 0.0);  // 1.8 m from the base
  const Vantage v = SolveVantage(arm, point, TouchPose(arm, -0.15, 0.0, 0.2));
  EXPECT_FALSE(v.from_above);
  ASSERT_TRUE(v.ik.ok());
  const ArmFrames f = ForwardKinematics(arm, v.ik.q);
  EXPECT_GT(f.gaze().dot((point - f.X_WH.translation()).normalized()), std::cos(3e-3));
}

TEST(VantageTest, AJointPathThatDipsIntoTheTableIsNotClear) {
  const ArmModel arm = ArmModel::Ripley();
  // Leaning out with the elbow bent, the forearm rolled to the left, then to the right: the
  // straight joint path rolls it through pointing down, into the table.
  JointVector left = JointVector::Zero(), right = JointVector::Zero(), down = JointVector::Zero();
  left << 0.0, 1.3, -1.45, 2.0, 0.0, 0.0, 0.0;
  right << 0.0, 1.3, 1.45, 2.0, 0.0, 0.0, 0.0;
  down << 0.0, 1.3, 0.0, 2.0, 0.0, 0.0, 0.0;
  ASSERT_GT(LowestPoint(arm, left), 0.05);
  ASSERT_GT(LowestPoint(arm, right), 0.05);
  ASSERT_LT(LowestPoint(arm, down), 0.0);
  EXPECT_FALSE(JointPathClear(arm, left, right, 0.05));
  JointVector turned = left;
  turned[0] = 1.0;  // the base's yaw changes no height
  EXPECT_TRUE(JointPathClear(arm, left, turned, 0.05));
}

}  // namespace
}  // namespace simrip
