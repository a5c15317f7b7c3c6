// SimRip tests — a real camera's calibration: read from the file OpenCV's calibration tools
// write, every bad value refused naming its key, and frames rectified to the calibration's
// pinhole (undistorted, and resampled from another size of the same aspect).
#include "recorder/camera_calibration.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "recorder/ingest_source.hpp"
#include "tests/recorder/distortion.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

using testing::Lens;
using testing::TempFolder;

const cv::Matx33d kMatrix(600.0, 0.0, 321.5, 0.0, 598.0, 239.0, 0.0, 0.0, 1.0);
const cv::Mat kDistortion = (cv::Mat_<double>(1, 5) << -0.25, 0.08, 0.001, -0.0005, -0.01);

//! A 4x4 mount: the camera 5 cm ahead of the head, turned 90° as SimRip's camera frame is.
cv::Mat Mount() {
  return (cv::Mat_<double>(4, 4) << 0, 0, 1, 0.05, -1, 0, 0, 0, 0, -1, 0, 0.02, 0, 0, 0, 1);
}

//! Writes a calibration as OpenCV's calibration sample does, then lets `change` alter it.
std::filesystem::path WriteCalibration(const TempFolder& folder, const std::string& name,
                                       const std::function<void(cv::FileStorage&)>& change = {}) {
  const std::filesystem::path path = folder / name;
  cv::FileStorage file(path.string(), cv::FileStorage::WRITE);
  if (change) {
    change(file);
  } else {
    file << "image_width" << 640 << "image_height" << 480 << "camera_matrix" << cv::Mat(kMatrix)
         << "distortion_coefficients" << kDistortion << "head_to_camera" << Mount();
  }
  file.release();
  return path;
}

TEST(CameraCalibrationTest, ReadsWhatOpenCVsCalibrationWrites) {
  TempFolder folder("calibration");
  const auto calibration = ReadCalibration(WriteCalibration(folder, "camera.yaml"));
  ASSERT_TRUE(calibration.has_value()) << calibration.error();
  EXPECT_EQ(calibration->size, cv::Size(640, 480));
  EXPECT_EQ(calibration->camera_matrix, kMatrix);
  ASSERT_EQ(calibration->distortion.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(calibration->distortion[i], kDistortion.at<double>(i));
  ASSERT_TRUE(calibration->X_HC.has_value());
  EXPECT_TRUE(calibration->X_HC->translation().isApprox(Eigen::Vector3d(0.05, 0.0, 0.02)));
  EXPECT_TRUE(calibration->X_HC->linear().col(2).isApprox(Eigen::Vector3d(1, 0, 0)));  // optical axis along the gaze
  const render::Intrinsics pinhole = PinholeOf(*calibration);
  EXPECT_EQ(pinhole.width, 640);
  EXPECT_EQ(pinhole.fx, 600.0);
  EXPECT_EQ(pinhole.fy, 598.0);
  EXPECT_EQ(pinhole.cx, 321.5);
  EXPECT_EQ(pinhole.cy, 239.0);
}

TEST(CameraCalibrationTest, WithoutDistortionOrMountTheLensIsAPinholeOnTheArmsMount) {
  TempFolder folder("calibration");
  const auto calibration = ReadCalibration(WriteCalibration(folder, "camera.yaml", [](cv::FileStorage& file) {
    file << "image_width" << 1280 << "image_height" << 720 << "camera_matrix" << cv::Mat(kMatrix);
  }));
  ASSERT_TRUE(calibration.has_value()) << calibration.error();
  EXPECT_TRUE(calibration->distortion.empty());
  EXPECT_FALSE(calibration->X_HC.has_value());
}

TEST(CameraCalibrationTest, EveryBadValueIsRefusedNamingItsKey) {
  TempFolder folder("calibration");
  const cv::Mat matrix(kMatrix);
  const auto size = [](cv::FileStorage& file) { file << "image_width" << 640 << "image_height" << 480; };
  struct Case {
    std::string what;
    std::function<void(cv::FileStorage&)> write;
    std::string named;
  };
  const std::vector<Case> cases{
      {"no width", [&](cv::FileStorage& f) { f << "image_height" << 480 << "camera_matrix" << matrix; }, "image_width"},
      {"zero height", [&](cv::FileStorage& f) { f << "image_width" << 640 << "image_height" << 0 << "camera_matrix" << matrix; },
       "image_height"},
      {"hostile width", [&](cv::FileStorage& f) { f << "image_width" << 1000000 << "image_height" << 480 << "camera_matrix" << matrix; },
       "image_width"},
      {"width in words", [&](cv::FileStorage& f) { f << "image_width" << "wide" << "image_height" << 480 << "camera_matrix" << matrix; },
       "image_width"},
      {"no matrix", [&](cv::FileStorage& f) { size(f); }, "camera_matrix"},
      {"2x3 matrix", [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << cv::Mat(cv::Mat::eye(2, 3, CV_64F)); },
       "camera_matrix"},
      {"negative focal length",
       [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << cv::Mat(cv::Matx33d(-600, 0, 320, 0, 600, 240, 0, 0, 1)); },
       "camera_matrix"},
      {"skew", [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << cv::Mat(cv::Matx33d(600, 2, 320, 0, 600, 240, 0, 0, 1)); },
       "skew"},
      {"centre outside",
       [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << cv::Mat(cv::Matx33d(600, 0, 900, 0, 600, 240, 0, 0, 1)); },
       "principal point"},
      {"infinite focal length",
       [&](cv::FileStorage& f) {
         size(f);
         f << "camera_matrix" << cv::Mat(cv::Matx33d(std::numeric_limits<double>::infinity(), 0, 320, 0, 600, 240, 0, 0, 1));
       },
       "camera_matrix"},
      {"six coefficients", [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << matrix << "distortion_coefficients" << cv::Mat::zeros(1, 6, CV_64F); },
       "distortion_coefficients"},
      {"NaN coefficient",
       [&](cv::FileStorage& f) {
         size(f);
         f << "camera_matrix" << matrix << "distortion_coefficients"
           << (cv::Mat_<double>(1, 4) << 0.1, std::numeric_limits<double>::quiet_NaN(), 0, 0);
       },
       "distortion_coefficients"},
      {"mount with a scale",
       [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << matrix << "head_to_camera" << cv::Mat(2.0 * cv::Mat::eye(4, 4, CV_64F)); },
       "head_to_camera"},
      {"mount 3x3", [&](cv::FileStorage& f) { size(f); f << "camera_matrix" << matrix << "head_to_camera" << cv::Mat(cv::Mat::eye(3, 3, CV_64F)); },
       "head_to_camera"},
      {"mount 5 m away",
       [&](cv::FileStorage& f) {
         cv::Mat far = cv::Mat::eye(4, 4, CV_64F);
         far.at<double>(0, 3) = 5.0;
         size(f);
         f << "camera_matrix" << matrix << "head_to_camera" << far;
       },
       "head_to_camera"},
  };
  for (const Case& c : cases) {
    const auto read = ReadCalibration(WriteCalibration(folder, "bad.yaml", c.write));
    ASSERT_FALSE(read.has_value()) << c.what;
    EXPECT_NE(read.error().find(c.named), std::string::npos) << c.what << ": " << read.error();
    EXPECT_EQ(read.error().find('\n'), std::string::npos) << c.what << ": one line";
  }
  EXPECT_NE(ReadCalibration(folder / "absent.yaml").error().find("cannot read"), std::string::npos);
  {
    std::ofstream(folder / "garbage.yaml") << "%YAML:1.0\n---\nimage_width: [ 640\n";
  }
  EXPECT_FALSE(ReadCalibration(folder / "garbage.yaml").has_value());
}

//! A test frame with edges everywhere: a grid of coloured squares on grey.
cv::Mat Checkerboard(cv::Size size) {
  cv::Mat frame(size, CV_8UC3, cv::Scalar(128, 128, 128));
  for (int y = 0; y < size.height; y += 40) {
    for (int x = (y / 40 % 2) * 40; x < size.width; x += 80) {
      cv::rectangle(frame, cv::Rect(x, y, 40, 40), cv::Scalar((x * 7) % 256, (y * 5) % 256, 200), cv::FILLED);
    }
  }
  return frame;
}

//! Mean absolute difference per channel over the frame less a border of `margin` pixels.
double MeanDifference(const cv::Mat& a, const cv::Mat& b, int margin) {
  const cv::Rect inner(margin, margin, a.cols - 2 * margin, a.rows - 2 * margin);
  cv::Mat difference;
  cv::absdiff(a(inner), b(inner), difference);
  const cv::Scalar mean = cv::mean(difference);
  return (mean[0] + mean[1] + mean[2]) / 3.0;
}

CameraCalibration Calibration(const cv::Mat& distortion) {
  CameraCalibration calibration;
  calibration.size = {640, 480};
  calibration.camera_matrix = kMatrix;
  calibration.distortion.assign(distortion.begin<double>(), distortion.end<double>());
  return calibration;
}

TEST(FrameRectifierTest, ADistortedFrameComesBackToThePinholeView) {
  const cv::Mat pinhole = Checkerboard({640, 480});
  const cv::Mat recorded = Lens(pinhole.size(), kMatrix, kDistortion).Record(pinhole);
  FrameRectifier rectifier(Calibration(kDistortion));
  const auto rectified = rectifier.Rectify(recorded);
  ASSERT_TRUE(rectified.has_value()) << rectified.error();
  ASSERT_EQ(rectified->size(), cv::Size(640, 480));
  const double left = MeanDifference(recorded, pinhole, 40);
  const double after = MeanDifference(*rectified, pinhole, 40);
  std::printf("mean difference from the pinhole view: %.1f as recorded, %.1f rectified\n", left, after);
  EXPECT_GT(left, 10.0);  // the distortion moves edges by pixels
  EXPECT_LT(after, 0.1 * left);
}

TEST(FrameRectifierTest, AnotherSizeOfTheSameAspectIsSeenThroughTheScaledLens) {
  const cv::Mat pinhole = Checkerboard({640, 480});
  // The same camera recording at twice the resolution: its matrix scaled, the same distortion.
  cv::Mat large;
  cv::resize(pinhole, large, {1280, 960}, 0, 0, cv::INTER_LINEAR);
  const cv::Matx33d scaled(1200.0, 0.0, 643.5, 0.0, 1196.0, 478.5, 0.0, 0.0, 1.0);
  const cv::Mat recorded = Lens(large.size(), scaled, kDistortion).Record(large);
  FrameRectifier rectifier(Calibration(kDistortion));
  const auto rectified = rectifier.Rectify(recorded);
  ASSERT_TRUE(rectified.has_value()) << rectified.error();
  ASSERT_EQ(rectified->size(), cv::Size(640, 480));
  EXPECT_LT(MeanDifference(*rectified, pinhole, 40), 6.0);
  cv::Mat small;
  cv::resize(recorded, small, {640, 480}, 0, 0, cv::INTER_AREA);
  EXPECT_LT(MeanDifference(*rectified, pinhole, 40), 0.3 * MeanDifference(small, pinhole, 40));
}

TEST(FrameRectifierTest, AnUndistortedFrameOfTheCalibratedSizePassesUntouched) {
  FrameRectifier rectifier(PinholeCalibration(DefaultHeadIntrinsics()));
  const cv::Mat frame = Checkerboard({640, 480});
  const auto same = rectifier.Rectify(frame);
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->data, frame.data);
  const auto half = rectifier.Rectify(Checkerboard({320, 240}));
  ASSERT_TRUE(half.has_value());
  EXPECT_EQ(half->size(), cv::Size(640, 480));
}

TEST(FrameRectifierTest, FramesOfAnotherAspectOrTypeAreRefusedWithTheReason) {
  FrameRectifier rectifier(PinholeCalibration(DefaultHeadIntrinsics()));
  const auto wide = rectifier.Rectify(cv::Mat(360, 640, CV_8UC3, cv::Scalar::all(90)));
  ASSERT_FALSE(wide.has_value());
  EXPECT_NE(wide.error().find("640x360"), std::string::npos) << wide.error();
  EXPECT_NE(wide.error().find("640x480"), std::string::npos) << wide.error();
  EXPECT_FALSE(rectifier.Rectify(cv::Mat(480, 640, CV_8UC1, cv::Scalar::all(90))).has_value());
  EXPECT_FALSE(rectifier.Rectify(cv::Mat()).has_value());
  // Within 1% of the aspect is the same camera: 642x480 is 0.3% wider.
  EXPECT_TRUE(rectifier.Rectify(cv::Mat(480, 642, CV_8UC3, cv::Scalar::all(90))).has_value());
}

}  // namespace
}  // namespace simrip
