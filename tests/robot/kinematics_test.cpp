// SimRip — tests of forward kinematics and the Jacobian.
#include "robot/kinematics.hpp"

#include <random>

#include <gtest/gtest.h>

namespace simrip {
namespace {

JointVector RandomConfiguration(const ArmModel& arm, std::mt19937_64& rng) {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) {
    q[i] = std::uniform_real_distribution<double>(arm.joints[i].min_angle, arm.joints[i].max_angle)(rng);
  }
  return q;
}

TEST(RobotKinematicsTest, StraightArmPutsTheGraspPointOnTop) {
  const ArmModel arm = ArmModel::Ripley();
  const ArmFrames f = ForwardKinematics(arm, JointVector::Zero());
  const double top = arm.StraightLength() - arm.gripper.finger_size.z() / 2.0;
  EXPECT_LT((f.grasp_W - (arm.base + Eigen::Vector3d(0, 0, top))).norm(), 1e-12);
  EXPECT_TRUE(f.approach().isApprox(Eigen::Vector3d::UnitZ()));
  // The camera looks along the head's +x; image "down" is toward the base.
  EXPECT_TRUE(f.X_WC.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(f.X_WC.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(f.X_WC.translation().x(), arm.base.x() + arm.head_size.x() / 2.0, 1e-12);
}

TEST(RobotKinematicsTest, JacobianMatchesFiniteDifferences) {
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = RandomConfiguration(arm, rng);
    const ArmFrames f = ForwardKinematics(arm, q);
    const auto J = PointJacobian(f, f.grasp_W);
    const double h = 1e-6;
    for (int j = 0; j < kArmJoints; ++j) {
      JointVector qh = q;
      qh[j] += h;
      const ArmFrames fh = ForwardKinematics(arm, qh);
      const Eigen::Vector3d dp = (fh.grasp_W - f.grasp_W) / h;
      const Eigen::AngleAxisd turn(fh.X_WH.linear() * f.X_WH.linear().transpose());
      const Eigen::Vector3d dw = turn.axis() * turn.angle() / h;
      EXPECT_LT((dp - J.block<3, 1>(0, j)).norm(), 1e-5) << "joint " << j;
      EXPECT_LT((dw - J.block<3, 1>(3, j)).norm(), 1e-5) << "joint " << j;
    }
  }
}

}  // namespace
}  // namespace simrip
