// SimRip — the vision pipeline's own contract: frames it refuses, and the user's head found by
// OpenCV's face cascade on a frame showing a face (a real robot's case), projected onto the
// head surface from the camera pose.
#include "perception/vision.hpp"

#include <gtest/gtest.h>

#include "render/camera.hpp"
#include "sensing/table_projection.hpp"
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

TEST(VisionTest, TheFaceDetectorRunsOnOneFrameInNAndTheFramesBetweenKeepItsHead) {
  VisionConfig config;
  config.head_detector = HeadDetector::kFace;
  config.face_every = 3;
  Vision vision(kIntrinsics, config);
  const Eigen::Vector3d head_W(0.75, -0.1, 0.35);
  const render::Camera camera{kIntrinsics, *render::LookAt({-0.38, 0.0, 0.865}, {0.75, 0.0, 0.35})};
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(105, 140, 170));
  cv::Mat face = blank.clone();
  const Eigen::Vector2d uv = *render::Project(camera, head_W);
  testing::DrawFace(face, {uv.x(), uv.y()}, kIntrinsics.fx * 0.15 / (camera.X_WC.inverse() * head_W).z());
  // Frames 1 to 3 show the face, 4 to 7 do not: the detector runs on 1, 4 and 7.
  std::vector<bool> seen;
  for (int frame = 1; frame <= 7; ++frame) seen.push_back(vision.See(frame <= 3 ? face : blank, camera.X_WC).user_head_W.has_value());
  EXPECT_EQ(seen, (std::vector<bool>{true, true, true, false, false, false, false}));
  EXPECT_EQ(vision.counts().face_runs, 3);
  EXPECT_EQ(vision.counts().heads, 3);
  config.face_every = 0;
  EXPECT_THROW(Vision(kIntrinsics, config), std::invalid_argument);
}

TEST(VisionTest, TheHandsReachCoversItsImageOnTheHandsPlane) {
  // A skin-coloured patch, lit, seen from above: the largest skin region that is no head.
  const render::Camera camera{kIntrinsics, *render::LookAt({-0.3, 0.0, 0.55}, {-0.05, 0.05, 0.0})};
  for (const cv::Rect box : {cv::Rect(250, 200, 130, 90), cv::Rect(40, 300, 80, 150), cv::Rect(560, 20, 80, 70)}) {
    Vision vision(kIntrinsics);
    cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(105, 140, 170));
    frame(box).setTo(cv::Scalar(138 * 0.9, 172 * 0.9, 224 * 0.9));  // the simulator's skin tone, BGR, lit
    const FramePercepts percepts = vision.See(frame, camera.X_WC);
    ASSERT_TRUE(percepts.hand.has_value()) << box;
    const HandPercept& hand = *percepts.hand;
    const auto centre = sensing::PixelOnPlane(kIntrinsics, camera.X_WC, box.x + box.width / 2.0, box.y + box.height / 2.0,
                                              kHandHeight);
    EXPECT_LT((hand.p_W - *centre).norm(), 0.01) << box;
    // Every corner of the patch, cast on the hand's plane, lies within the reach; the farthest
    // at it (the box filter rounds the mask's outline by a few pixels).
    double farthest = 0.0;
    for (const cv::Point corner : {box.tl(), box.br(), cv::Point(box.x, box.br().y), cv::Point(box.br().x, box.y)}) {
      const auto on_plane = sensing::PixelOnPlane(kIntrinsics, camera.X_WC, corner.x, corner.y, kHandHeight);
      farthest = std::max(farthest, (on_plane->head<2>() - hand.p_W.head<2>()).norm());
    }
    EXPECT_NEAR(hand.reach, farthest, 0.01) << box;
  }
}

}  // namespace
}  // namespace simrip
