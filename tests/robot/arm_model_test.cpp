// SimRip — tests of Ripley's description: limits, lengths.
#include "robot/arm_model.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(ArmModelTest, ClampKeepsAnglesWithinTheirLimits) {
  const ArmModel arm = ArmModel::Ripley();
  JointVector q = JointVector::Constant(10.0);
  q[3] = -10.0;
  const JointVector c = arm.Clamp(q);
  EXPECT_TRUE(arm.WithinLimits(c));
  EXPECT_FALSE(arm.WithinLimits(q));
  EXPECT_DOUBLE_EQ(c[0], arm.joints[0].max_angle);
  EXPECT_DOUBLE_EQ(c[3], arm.joints[3].min_angle);
}

TEST(ArmModelTest, CameraMountIsARotationLookingAlongTheHeadsX) {
  const ArmModel arm = ArmModel::Ripley();
  const Eigen::Matrix3d R = arm.camera.X_HC.linear();
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d::UnitX()));
}

}  // namespace
}  // namespace simrip
