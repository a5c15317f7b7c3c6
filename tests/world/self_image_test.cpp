#include "world/self_image.hpp"

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"
#include "tests/world/run_scenario.hpp"

namespace simrip {
namespace {

TEST(SelfImageTest, TheWorldModelsDefaultsAreRipleysGeometry) {
  const ArmModel arm = ArmModel::Ripley();
  const WorldModel world;
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(arm.base[i], world.robot_base[i]);
    EXPECT_DOUBLE_EQ(arm.head_size[i], world.head_size[i]);
  }
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_DOUBLE_EQ(arm.links[i].length, world.link_lengths[i]);
    EXPECT_DOUBLE_EQ(arm.links[i].radius, world.link_radius);
    EXPECT_EQ(arm.joints[i].axis, i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY());
  }
}

TEST(SelfImageTest, TheSelfImageIsRipleysGeometry) {
  const ArmModel image = SelfImageArm(WorldModel{});
  const ArmModel ripley = ArmModel::Ripley();
  JointVector q;
  q << 0.3, 0.9, -0.4, 1.1, 0.2, 0.7, -0.5;
  const ArmFrames a = ForwardKinematics(image, q);
  const ArmFrames b = ForwardKinematics(ripley, q);
  for (int i = 0; i < kArmJoints; ++i) EXPECT_LT((a.link_centre_W[i] - b.link_centre_W[i]).norm(), 1e-12);
  EXPECT_TRUE(a.X_WH.isApprox(b.X_WH, 1e-12));
}

TEST(SelfImageTest, AnotherWorldModelMovesTheSelfImage) {
  WorldModel model;
  model.robot_base = {-0.5, 0.1, 0.0};
  model.link_lengths[1] = 0.3;
  const ArmFrames frames = ForwardKinematics(SelfImageArm(model), JointVector::Zero());
  EXPECT_TRUE(frames.X_WL[0].translation().isApprox(Eigen::Vector3d(-0.5, 0.1, 0.0)));
  EXPECT_NEAR(frames.link_centre_W[1].z(), model.link_lengths[0] + 0.15, 1e-12);
}

TEST(SelfImageTest, SensedAnglesKeepTheSensorsFloats) {
  RobotReading reading;
  reading.joints[2] = 0.1f;
  EXPECT_EQ(SensedAngles(reading)[2], static_cast<double>(0.1f));
}

}  // namespace
}  // namespace simrip
