// SimRip — the vision pipeline's own contract: frames it refuses, and the user's head found by
// OpenCV's face cascade on a frame showing a face (a real robot's case), projected onto the
// head surface from the camera pose.
#include "perception/vision.hpp"

#include <gtest/gtest.h>

#include "render/camera.hpp"
#include "tests/sensing/drawn_face.hpp"

namespace simrip {
namespace {

const render::Intrinsics kIntrinsics = render::IntrinsicsFromHorizontalFov(640, 480, 1.0);

TEST(VisionTest, FramesOfTheWrongSizeOrTypeAreRefusedBeforeAnythingChanges) {
  Vision vision(kIntrinsics);
  const Eigen::Isometry3d X_WC = *render::LookAt({-0.45, 0.0, 0.6}, {0.05, 0.0, 0.0});
  EXPECT_THROW(vision.See(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(100)), X_WC), std::invalid_argument);
  EXPECT_THROW(vision.See(cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(100)), X_WC), std::invalid_argument);
  EXPECT_THROW(vision.See(cv::Mat(), X_WC), std::invalid_argument);
  EXPECT_EQ(vision.counts().frames, 0);
}

TEST(VisionTest, TheFaceDetectorFindsTheUsersHeadOnARealLookingFrame) {
  VisionConfig config;
  config.head_detector = HeadDetector::kFace;
  Vision vision(kIntrinsics, config);
  // The robot's camera looks across the table at a user seated on the far side.
  const Eigen::Vector3d head_W(0.75, -0.1, 0.35);
  const render::Camera camera{kIntrinsics, *render::LookAt({-0.38, 0.0, 0.865}, {0.75, 0.0, 0.35})};
  cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(105, 140, 170));  // the table's colour, BGR
  const Eigen::Vector2d uv = *render::Project(camera, head_W);
  const double depth = (camera.X_WC.inverse() * head_W).z();
  testing::DrawFace(frame, {uv.x(), uv.y()}, kIntrinsics.fx * 0.15 / depth);
  const FramePercepts percepts = vision.See(frame, camera.X_WC);
  ASSERT_TRUE(percepts.user_head_W.has_value());
  EXPECT_LT((*percepts.user_head_W - head_W).norm(), 0.03);
  EXPECT_EQ(vision.counts().heads, 1);

  // The same frame without the face: no head.
  Vision blank(kIntrinsics, config);
  EXPECT_FALSE(blank.See(cv::Mat(480, 640, CV_8UC3, cv::Scalar(105, 140, 170)), camera.X_WC).user_head_W);
}

}  // namespace
}  // namespace simrip
