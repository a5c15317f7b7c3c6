// SimRip — inverse kinematics: round trips through forward kinematics, and refusals.
#include "robot/inverse_kinematics.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"

namespace simrip {
namespace {

//! A configuration whose every joint is well above the table, so it is a fair target.
JointVector RandomReachable(const ArmModel& arm, std::mt19937_64& rng) {
  for (;;) {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) {
      q[i] = std::uniform_real_distribution<double>(0.8 * arm.joints[i].min_angle, 0.8 * arm.joints[i].max_angle)(rng);
    }
    const ArmFrames f = ForwardKinematics(arm, q);
    bool above = f.grasp_W.z() > 0.05 && f.X_WH.translation().z() > 0.05;
    for (int i = 1; i < kArmJoints; ++i) above = above && f.X_WL[i].translation().z() > 0.05;
    if (above) return q;
  }
}

//! The span worked by hand from the links: shoulder (joint 1) to wrist (joint 5) is
//! sqrt(a² + b² + 2ab·cos q3) for upper arm a (links 1-2) and forearm b (links 3-4); from
//! above, joint 5 hangs over the grasp point by links 5-6, half the head and the grasp offset.
struct TopDownSpan {
  explicit TopDownSpan(const ArmModel& arm)
      : shoulder(arm.base + Eigen::Vector3d(0, 0, arm.links[0].length)),
        hand(arm.links[5].length + arm.links[6].length + arm.head_size.z() / 2.0 + arm.GraspOffset()) {
    const double a = arm.links[1].length + arm.links[2].length, b = arm.links[3].length + arm.links[4].length;
    nearest = std::sqrt(a * a + b * b + 2.0 * a * b * std::cos(arm.joints[3].max_angle));
    farthest = a + b;
  }
  double WristDistance(const Eigen::Vector3d& grasp) const { return (grasp + Eigen::Vector3d(0, 0, hand) - shoulder).norm(); }

  Eigen::Vector3d shoulder;
  double hand = 0.0;
  double nearest = 0.0;
  double farthest = 0.0;
};

TEST(InverseKinematicsTest, RoundTripsRandomReachablePosesWithApproach) {
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(11);
  int solved = 0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    const JointVector q_true = RandomReachable(arm, rng);
    const ArmFrames truth = ForwardKinematics(arm, q_true);
    const ReachTarget target{truth.grasp_W, truth.approach(), std::nullopt};
    const IkResult r = SolveReach(arm, target, JointVector::Zero());
    if (!r.ok()) continue;
    ++solved;
    const ArmFrames f = ForwardKinematics(arm, r.q);
    EXPECT_LT((f.grasp_W - truth.grasp_W).norm(), 2e-4);
    EXPECT_LT(std::acos(std::clamp(f.approach().dot(truth.approach()), -1.0, 1.0)), 2e-3);
    EXPECT_TRUE(arm.WithinLimits(r.q));
  }
  // A few true poses may be found only near a limit the restarts do not visit.
  EXPECT_GE(solved, trials * 9 / 10);
}

TEST(InverseKinematicsTest, ReachesTableTopPointsFromAboveWithinTheAnnulusTheLinksAllow) {
  // From above, links 5, 6, the head and fingers hang straight down, so joint 5 sits over the
  // grasp point, and the upper arm and forearm must span shoulder to joint 5: between the elbow
  // folded to its limit and straight. Points well inside that annulus are reached, and points
  // well beyond it refused.
  const ArmModel arm = ArmModel::Ripley();
  const TopDownSpan span(arm);
  int solved = 0, refused = 0;
  for (double x = -0.45; x <= 0.45; x += 0.05) {
    for (double y = -0.6; y <= 0.6; y += 0.1) {
      const Eigen::Vector3d point(x, y, 0.035);
      const double distance = span.WristDistance(point);
      const IkResult r = SolveReach(arm, {point, Eigen::Vector3d(0, 0, -1), std::nullopt}, JointVector::Zero());
      if (distance > span.nearest + 0.03 && distance < span.farthest - 0.03) {
        EXPECT_TRUE(r.ok()) << x << "," << y << " " << IkStatusName(r.status) << " " << r.position_error;
        EXPECT_LT(r.position_error, 2e-4);
        solved += r.ok();
      } else if (distance > span.farthest + 0.01) {
        EXPECT_FALSE(r.ok()) << x << "," << y;
        EXPECT_GT(r.position_error + r.angle_error, 1e-3);
        refused += !r.ok();
      }
    }
  }
  EXPECT_GT(solved, 20);
  EXPECT_GT(refused, 20);
}

TEST(InverseKinematicsTest, FullOrientationWithClosingAxis) {
  const ArmModel arm = ArmModel::Ripley();
  const ReachTarget target{{-0.1, 0.1, 0.05}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0)};
  const IkResult r = SolveReach(arm, target, JointVector::Zero());
  ASSERT_TRUE(r.ok());
  const ArmFrames f = ForwardKinematics(arm, r.q);
  EXPECT_GT(std::abs(f.closing_axis().x()), 0.999);
}

TEST(InverseKinematicsTest, TrackingAlongManyMovesKeepsTheArmUnrolledAndItsElbowUp) {
  // The controller tracks each move's path from the last joint target, move after move. The
  // task leaves the arm a freedom it does not fix; without a preference the arm wandered along
  // it into rolled, flipped poses pinned at its limits.
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> x(-0.25, -0.02), y(-0.2, 0.2), z(0.05, 0.25);
  for (const double step : {0.0, IkOptions{}.posture_step}) {
    IkOptions options;
    options.posture_step = step;
    // From the robot's ready pose: over the table's near part, fingers down, closing along y.
    JointVector q =
        SolveReach(arm, {{-0.15, 0.0, 0.2}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()}, JointVector::Zero()).q;
    double worst_roll = 0.0, lowest_elbow = 1e9;
    int missed = 0;  // moves that ended more than a millimetre off their point
    for (int move = 0; move < 40; ++move) {
      const Eigen::Vector3d from = ForwardKinematics(arm, q).grasp_W, to(x(rng), y(rng), z(rng));
      for (int tick = 1; tick <= 200; ++tick) {  // a second's path, 5 ms ticks, 4 iterations each
        const ReachTarget target{from + (to - from) * tick / 200.0, Eigen::Vector3d(0, 0, -1), {}};
        q = TrackReach(arm, target, q, 4, options).q;
      }
      for (int i = 2; i < kArmJoints; i += 2) worst_roll = std::max(worst_roll, std::abs(q[i]));
      lowest_elbow = std::min(lowest_elbow, q[3]);
      missed += (ForwardKinematics(arm, q).grasp_W - to).norm() > 1e-3;
    }
    std::printf("posture step %.2f: worst roll %.2f rad, lowest elbow %.2f rad, %d of 40 moves missed\n", step,
                worst_roll, lowest_elbow, missed);
    if (step > 0.0) {
      EXPECT_EQ(missed, 0);
      EXPECT_LT(worst_roll, 0.3);
      EXPECT_GE(lowest_elbow, -0.05);
    }
  }
}

TEST(InverseKinematicsTest, FingersClosingAlongXOrYTurnTheHandNotTheArm) {
  // Seeded moves over the grasp area, each ending with the fingers closing along W's x or y as
  // a grasp among neighbours asks: the hand's own roll turns them. Before, the arm's other
  // rolls took a share of every turn and kept it, and a quarter turn back went the long way
  // round, into poses pinned at a limit.
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> x(-0.25, -0.02), y(-0.2, 0.2), z(0.04, 0.15);
  JointVector q =
      SolveReach(arm, {{-0.15, 0.0, 0.2}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()}, JointVector::Zero()).q;
  double worst_roll = 0.0, nearest_limit = 1e9;
  int missed = 0;
  for (int move = 0; move < 40; ++move) {
    const Eigen::Vector3d from = ForwardKinematics(arm, q).grasp_W, to(x(rng), y(rng), z(rng));
    const Eigen::Vector3d across = move % 2 == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    for (int tick = 1; tick <= 200; ++tick) {
      const ReachTarget target{from + (to - from) * tick / 200.0, Eigen::Vector3d(0, 0, -1), across};
      q = TrackReach(arm, target, q, 4, IkOptions{}).q;
    }
    for (const int i : {2, 4}) worst_roll = std::max(worst_roll, std::abs(q[i]));
    for (int i = 0; i < kArmJoints; ++i) {
      nearest_limit = std::min({nearest_limit, q[i] - arm.joints[i].min_angle, arm.joints[i].max_angle - q[i]});
    }
    const ArmFrames f = ForwardKinematics(arm, q);
    missed += (f.grasp_W - to).norm() > 1e-3 || std::abs(f.closing_axis().dot(across)) < 0.999;
  }
  std::printf("worst arm roll %.2f rad, nearest limit %.2f rad, %d of 40 moves missed\n", worst_roll, nearest_limit, missed);
  EXPECT_EQ(missed, 0);
  EXPECT_LT(worst_roll, 0.1);
  EXPECT_GT(nearest_limit, 0.1);
}

TEST(InverseKinematicsTest, FromAnElbowBentDownItFindsTheArmWithItsElbowUpAndOffItsLimits) {
  // Seeded targets over the grasp area, fingers down, solved from an elbow bent down (a pose a
  // look left in a soak): the solution nearest that seed bent the elbow further down and
  // pinned the wrist at its limit, where the plant's arm fell short of the point.
  const ArmModel arm = ArmModel::Ripley();
  JointVector elbow_down;
  elbow_down << -0.08, 0.57, 0.0, -0.28, 0.0, 1.04, 0.0;
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> x(-0.2, -0.05), y(-0.15, 0.15), z(0.04, 0.15);
  for (int trial = 0; trial < 20; ++trial) {
    const ReachTarget target{{x(rng), y(rng), z(rng)}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()};
    const IkResult r = SolveReach(arm, target, elbow_down);
    ASSERT_TRUE(r.ok()) << "trial " << trial;
    EXPECT_GE(r.q[3], -0.05) << "trial " << trial << ": the elbow bends up";
    for (int i = 0; i < kArmJoints; ++i) {
      EXPECT_GT(std::min(r.q[i] - arm.joints[i].min_angle, arm.joints[i].max_angle - r.q[i]), 0.05)
          << "trial " << trial << ", joint " << i;
    }
  }
}

TEST(InverseKinematicsTest, FromAShoulderLeantDownItFindsTheArmWithItsElbowAboveTheTokens) {
  // Seeded hovers over the robot's half, fingers down, solved from the pose a soak's weigh
  // ended in: the shoulder leant 1.84 rad forward, the wrist at its limit and the elbow 3 cm
  // above the table, lying on a block. The solve must lift the elbow clear of the tokens.
  const ArmModel arm = ArmModel::Ripley();
  JointVector leant;
  leant << 0.218, 1.836, -2.250, 2.122, -1.629, -2.45, 2.896;
  ASSERT_FALSE(ElbowClear(arm, leant)) << "the seed itself lays the elbow among the tokens";
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> x(-0.3, -0.05), y(-0.25, 0.05), z(0.1, 0.16);
  for (int trial = 0; trial < 20; ++trial) {
    const ReachTarget target{{x(rng), y(rng), z(rng)}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()};
    const IkResult r = SolveReach(arm, target, leant);
    ASSERT_TRUE(r.ok()) << "trial " << trial;
    EXPECT_GE(ForwardKinematics(arm, r.q).X_WL[3].translation().z(), kElbowClearance) << "trial " << trial;
  }
}

TEST(InverseKinematicsTest, AtTheEdgeOfTheLimitsABestWithinAMillimetreCountsAsSolved) {
  // A target from a seeded sweep over the workspace, high over its far corner near the joint
  // limits: every start stalls short of it by under a millimetre, finer than the controller
  // tracks. A soak's lift after a put failed so, "no solution within the joint limits (best
  // misses by 0.000 m, 0.001 rad)".
  const ArmModel arm = ArmModel::Ripley();
  JointVector seed;
  seed << 1.663980, 0.212761, 0.365075, 1.937572, -0.715590, -0.103877, -1.923728;
  const ReachTarget target{{0.1971, 0.4429, 0.2863}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()};
  IkOptions strict;
  strict.accept_position = strict.accept_angle = 0.0;
  const IkResult stalled = SolveReach(arm, target, seed, strict);
  ASSERT_FALSE(stalled.ok());
  EXPECT_GT(stalled.position_error, strict.position_tolerance);
  const IkResult r = SolveReach(arm, target, seed);
  EXPECT_TRUE(r.ok());
  EXPECT_LE(r.position_error, IkOptions{}.accept_position);
  EXPECT_LE(r.angle_error, IkOptions{}.accept_angle);
}

TEST(InverseKinematicsTest, EveryTopDownPoseThatExistsIsFound) {
  // Seeded poses with the fingers straight down, each found by polishing a random
  // configuration within the limits: a solution exists for each, and the solve from the
  // upright arm must find one, never refusing it as out of reach or too near. A joint at its
  // limit is held there while the others make up its share (before, 2 of 500 such targets
  // with the closing axis fixed stalled short).
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(1703);
  IkOptions local;
  local.restarts = 0;
  int targets = 0;
  while (targets < 150) {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) {
      q[i] = std::uniform_real_distribution<double>(arm.joints[i].min_angle, arm.joints[i].max_angle)(rng);
    }
    const Eigen::Vector3d point = ForwardKinematics(arm, q).grasp_W;
    if (LowestPoint(arm, q) < 0.01 || point.z() < 0.02 || point.z() > 0.35) continue;
    const ReachTarget target{point, Eigen::Vector3d(0, 0, -1), std::nullopt};
    if (!SolveReach(arm, target, q, local).ok()) continue;  // no top-down pose near q
    ++targets;
    const IkResult r = SolveReach(arm, target, JointVector::Zero());
    EXPECT_TRUE(r.ok()) << point.transpose() << ": " << DescribeFailure(r);
    // The hand's roll turns the fingers to close along y wherever they point down.
    const IkResult across = SolveReach(arm, {point, target.approach, Eigen::Vector3d::UnitY()}, JointVector::Zero());
    EXPECT_TRUE(across.ok()) << point.transpose() << ": " << DescribeFailure(across);
  }
}

TEST(InverseKinematicsTest, ATargetTheArmCannotSpanIsRefusedSayingHowFarOrHowNear) {
  const ArmModel arm = ArmModel::Ripley();
  const TopDownSpan span(arm);
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d in_front(arm.base.x() + 0.05, 0.0, 0.035), beyond(0.45, 0.45, 0.035);
  ASSERT_LT(span.WristDistance(in_front), span.nearest - 0.01);
  ASSERT_GT(span.WristDistance(beyond), span.farthest + 0.01);
  const IkResult near = SolveReach(arm, {in_front, down, std::nullopt}, JointVector::Zero());
  EXPECT_EQ(near.status, IkStatus::kTooNear);
  EXPECT_NEAR(near.position_error, span.nearest - span.WristDistance(in_front), 1e-9);
  EXPECT_EQ(DescribeFailure(near).rfind("too near the shoulder: ", 0), 0u) << DescribeFailure(near);
  const IkResult far = SolveReach(arm, {beyond, down, std::nullopt}, JointVector::Zero());
  EXPECT_EQ(far.status, IkStatus::kOutOfReach);
  EXPECT_NEAR(far.position_error, span.WristDistance(beyond) - span.farthest, 1e-9);
  char expected[64];
  std::snprintf(expected, sizeof expected, "out of reach: %.3f m too far", far.position_error);
  EXPECT_EQ(DescribeFailure(far), expected);
  // Without an approach the hand may fold back: a point above the one in front is reached.
  EXPECT_TRUE(SolveReach(arm, {in_front + Eigen::Vector3d(0, 0, 0.2), std::nullopt, std::nullopt}, JointVector::Zero()).ok());
  EXPECT_EQ(DescribeFailure(SolveReach(arm, {{-0.2, 0.0, 0.05}, down, std::nullopt}, JointVector::Zero())), "");
}

TEST(InverseKinematicsTest, RejectsTargetsOutOfReach) {
  const ArmModel arm = ArmModel::Ripley();
  const IkResult far = SolveReach(arm, {{0.6, 0.8, 0.0}, std::nullopt, std::nullopt}, JointVector::Zero());
  EXPECT_EQ(far.status, IkStatus::kOutOfReach);
  EXPECT_GT(far.position_error, 0.1);
  // Within the reach sphere but under the table top: no configuration keeps the arm above it.
  const IkResult under = SolveReach(arm, {{-0.2, 0.0, -0.2}, std::nullopt, std::nullopt}, JointVector::Zero());
  EXPECT_EQ(under.status, IkStatus::kNoSolutionWithinLimits);
  EXPECT_GT(under.position_error, 0.1);
}

TEST(InverseKinematicsTest, LookAtPointsTheGazeThroughThePoint) {
  const ArmModel arm = ArmModel::Ripley();
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(0.2, 0.3, 0.0), Eigen::Vector3d(0.0, -0.4, 0.0)}) {
    const IkResult r = SolveLookAt(arm, point, JointVector::Zero());
    ASSERT_TRUE(r.ok());
    const ArmFrames f = ForwardKinematics(arm, r.q);
    const Eigen::Vector3d to = (point - f.X_WH.translation()).normalized();
    EXPECT_GT(f.gaze().dot(to), std::cos(3e-3));
  }
}

}  // namespace
}  // namespace simrip
