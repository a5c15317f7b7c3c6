// SimRip — a real camera's calibration for ingest, read from the file OpenCV's own calibration
// tools write (cv::FileStorage YAML): the image size, the camera matrix, the distortion
// coefficients, and optionally the camera's mount on the head. Frames are rectified to the
// calibration's pinhole before vision sees them, so perception's one lens model holds.
#pragma once

#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "render/camera.hpp"

namespace simrip {

struct CameraCalibration {
  cv::Size size;                    //!< the frames it was calibrated on, pixels
  cv::Matx33d camera_matrix;        //!< fx 0 cx; 0 fy cy; 0 0 1 (pixel centres at integers)
  std::vector<double> distortion;   //!< OpenCV's order: k1 k2 p1 p2 [k3 [k4 k5 k6 [s1..s4 [tx ty]]]]
  std::optional<Eigen::Isometry3d> X_HC;  //!< the camera in the head frame, if the file gives it
};

//! The calibration of the simulated head camera: `intrinsics` with no distortion and no mount.
CameraCalibration PinholeCalibration(const render::Intrinsics& intrinsics);

//! Reads `image_width`, `image_height`, `camera_matrix` (3x3), `distortion_coefficients`
//! (4, 5, 8, 12 or 14 of them; absent means none) and `head_to_camera` (4x4 rigid transform,
//! optional) from a cv::FileStorage file (YAML, XML or JSON). Every other key is ignored. One
//! line naming the key and the reason when the file cannot be read or a value is wrong.
std::expected<CameraCalibration, std::string> ReadCalibration(const std::filesystem::path& path);

//! The pinhole that rectified frames are seen through: the calibration's size and matrix.
render::Intrinsics PinholeOf(const CameraCalibration& calibration);

//! Turns a camera's frames into rectified frames of the calibration's size: undistorted, and
//! for a frame of another size with the same aspect, resampled through the calibration's
//! matrix scaled to that size. A frame of the calibration's size with no distortion passes
//! through untouched.
class FrameRectifier {
 public:
  explicit FrameRectifier(CameraCalibration calibration);

  //! The rectified BGR frame, or why this frame cannot be: not 8-bit 3-channel, or an aspect
  //! other than the calibration's (more than 1% off).
  std::expected<cv::Mat, std::string> Rectify(const cv::Mat& bgr);

  const CameraCalibration& calibration() const { return calibration_; }

 private:
  //! Makes the remap tables for frames of `size` unless they are the last frame's.
  void MakeMapsFor(cv::Size size);

  CameraCalibration calibration_;
  bool distorted_ = false;
  cv::Size maps_size_;  //!< the frame size the tables are for: one size kept, so no stream of sizes fills memory
  cv::Mat map1_, map2_;
};

}  // namespace simrip
