#include "render/camera.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace simrip::render {
namespace {

Camera At(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  return Camera{IntrinsicsFromHorizontalFov(640, 480, M_PI / 3.0), LookAt(eye, target).value()};
}

TEST(IntrinsicsTest, HorizontalFovSetsSquarePixelsAndACentredPrincipalPoint) {
  const Intrinsics k = IntrinsicsFromHorizontalFov(640, 480, M_PI / 2.0);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 320.0, 1e-9);  // tan(45 deg) = 1: half the width
  EXPECT_NEAR(k.fy, 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_NEAR(IntrinsicsFromHorizontalFov(640, 480, M_PI / 3.0).fx, 320.0 / std::tan(M_PI / 6.0), 1e-9);
}

TEST(IntrinsicsTest, TheFieldOfViewEndsAtTheOuterPixelEdges) {
  const double hfov = 1.2;
  const Camera camera{IntrinsicsFromHorizontalFov(200, 100, hfov), Eigen::Isometry3d::Identity()};
  const double edge = std::tan(hfov / 2.0);
  EXPECT_NEAR(Project(camera, {-edge, 0.0, 1.0})->x(), -0.5, 1e-9);
  EXPECT_NEAR(Project(camera, {edge, 0.0, 1.0})->x(), 199.5, 1e-9);
}

TEST(ProjectTest, FollowsThePinholeModelAndRefusesPointsBehind) {
  Camera camera{Intrinsics{100, 80, 200.0, 150.0, 49.0, 41.0}, Eigen::Isometry3d::Identity()};
  camera.X_WC.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const auto uv = Project(camera, Eigen::Vector3d(1.1, 1.8, 5.0));  // (0.1, -0.2, 2) in C
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 200.0 * 0.05 + 49.0, 1e-12);
  EXPECT_NEAR(uv->y(), 150.0 * -0.1 + 41.0, 1e-12);
  EXPECT_FALSE(Project(camera, {1.0, 2.0, 2.0}));                   // behind
  EXPECT_FALSE(Project(camera, {1.5, 2.0, 3.0 + kNearDepth / 2}));  // in front of the near plane
}

TEST(PixelRayTest, HasUnitDepthAndProjectsBackToItsPixel) {
  const Camera camera = At({0.7, -0.4, 0.5}, {0.0, 0.1, 0.0});
  for (const Eigen::Vector2d& uv : {Eigen::Vector2d(0, 0), Eigen::Vector2d(639, 479), Eigen::Vector2d(100.25, 300.5)}) {
    const Eigen::Vector3d d_C = PixelRay(camera.intrinsics, uv.x(), uv.y());
    EXPECT_DOUBLE_EQ(d_C.z(), 1.0);
    const auto back = Project(camera, camera.X_WC * (2.5 * d_C));
    ASSERT_TRUE(back);
    EXPECT_NEAR((*back - uv).norm(), 0.0, 1e-9);
  }
}

TEST(LookAtTest, PutsTheTargetAtThePrincipalPointWithARigidPose) {
  const Eigen::Vector3d target(0.1, -0.2, 0.05);
  for (const Eigen::Vector3d& eye :
       {Eigen::Vector3d(1.2, 0.3, 0.6), Eigen::Vector3d(-0.6, 0.0, 0.8), Eigen::Vector3d(0.1, -0.2, 1.5),
        Eigen::Vector3d(0.1, -0.2, -1.0), Eigen::Vector3d(0.1, 0.9, 0.05)}) {
    const Camera camera = At(eye, target);
    const Eigen::Matrix3d R = camera.X_WC.linear();
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    const auto uv = Project(camera, target);
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), camera.intrinsics.cx, 1e-9) << eye.transpose();
    EXPECT_NEAR(uv->y(), camera.intrinsics.cy, 1e-9) << eye.transpose();
  }
}

TEST(LookAtTest, WorldUpIsImageUpAndTheRobotsLeftIsImageLeft) {
  // The robot's view along +x: +y (its left) is to the image's left, +z up.
  const Camera camera = At({-1.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
  EXPECT_LT(Project(camera, {0.0, 0.1, 0.0})->x(), camera.intrinsics.cx);
  EXPECT_LT(Project(camera, {0.0, 0.0, 0.1})->y(), camera.intrinsics.cy);
  EXPECT_NEAR(Project(camera, {0.0, 0.0, 0.1})->x(), camera.intrinsics.cx, 1e-9);
}

TEST(LookAtTest, StraightDownPutsTheUsersSideAtTheTop) {
  const Camera down = At({0.0, 0.0, 1.5}, {0.0, 0.0, 0.0});
  EXPECT_LT(Project(down, {0.1, 0.0, 0.0})->y(), down.intrinsics.cy);  // +x: toward the user
  EXPECT_LT(Project(down, {0.0, 0.1, 0.0})->x(), down.intrinsics.cx);  // +y: the robot's left
  const Camera up = At({0.0, 0.0, -1.5}, {0.0, 0.0, 0.0});
  EXPECT_LT(Project(up, {0.1, 0.0, 0.0})->y(), up.intrinsics.cy);
}

TEST(LookAtTest, RefusesCoincidentEyeAndTarget) {
  const auto pose = LookAt({0.2, 0.2, 0.2}, {0.2, 0.2, 0.2});
  ASSERT_FALSE(pose);
  EXPECT_NE(pose.error().find("coincide"), std::string::npos);
}

}  // namespace
}  // namespace simrip::render
