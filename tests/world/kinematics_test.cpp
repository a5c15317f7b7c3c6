#include "world/kinematics.hpp"

#include <numeric>

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(KinematicsTest, ZeroAnglesStandTheArmStraightUp) {
  const WorldModel model;
  const ArmPose pose = ForwardKinematics(model, {});
  double height = model.robot_base[2];
  for (int i = 0; i < kJointCount; ++i) {
    EXPECT_NEAR(pose.links[i].center.x(), model.robot_base[0], 1e-12);
    EXPECT_NEAR(pose.links[i].center.z(), height + model.link_lengths[i] / 2.0, 1e-12);
    height += model.link_lengths[i];
  }
  EXPECT_NEAR(pose.head.center.z(), height + model.head_size[2] / 2.0, 1e-12);
}

TEST(KinematicsTest, ShoulderPitchLeansTheArmTowardTheUser) {
  const WorldModel model;
  std::array<float, kJointCount> joints{};
  joints[1] = static_cast<float>(M_PI / 2.0);
  const ArmPose pose = ForwardKinematics(model, joints);
  // Everything past the shoulder now lies along +x at the shoulder's height.
  const double shoulder = model.robot_base[2] + model.link_lengths[0];
  EXPECT_NEAR(pose.links[1].center.z(), shoulder, 1e-6);
  EXPECT_NEAR(pose.links[1].center.x(), model.robot_base[0] + model.link_lengths[1] / 2.0, 1e-6);
  EXPECT_GT(pose.head.center.x(), pose.links[6].center.x());
}

TEST(KinematicsTest, BaseYawTurnsTheLeanedArmToTheRobotsLeft) {
  const WorldModel model;
  std::array<float, kJointCount> joints{};
  joints[0] = static_cast<float>(M_PI / 2.0);
  joints[1] = static_cast<float>(M_PI / 2.0);
  const ArmPose pose = ForwardKinematics(model, joints);
  EXPECT_GT(pose.head.center.y(), 0.5);  // +y is the robot's left
  EXPECT_NEAR(pose.head.center.x(), model.robot_base[0], 1e-6);
}

}  // namespace
}  // namespace simrip
