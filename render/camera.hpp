// SimRip — the renderer's pinhole camera: intrinsics, pose, projection and the look-at helper.
//
// Camera frame C is OpenCV's optical frame: origin at the pinhole, +z forward along the
// optical axis, +x to the right in the image, +y down in the image. Pixel (col, row) has its
// centre at (u, v) = (col, row), so u = fx * x_C / z_C + cx and a centred principal point is
// ((width - 1) / 2, (height - 1) / 2), as cv::projectPoints and cv::calibrateCamera assume.
#pragma once

#include <expected>
#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace simrip::render {

//! Surfaces nearer than this depth (metres along +z_C) are clipped.
inline constexpr double kNearDepth = 1e-3;

struct Intrinsics {
  int width = 0;    //!< pixels
  int height = 0;   //!< pixels
  double fx = 0.0;  //!< focal lengths, pixels
  double fy = 0.0;
  double cx = 0.0;  //!< principal point, pixels (pixel centres at integers)
  double cy = 0.0;
};

struct Camera {
  Intrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  //!< pose of the optical frame C in W
};

//! Square pixels, principal point at the image centre, `hfov` radians across the full width.
Intrinsics IntrinsicsFromHorizontalFov(int width, int height, double hfov);

//! X_WC of a camera at eye_W whose optical axis passes through target_W, with W's +z up in
//! the image. Looking straight down or up, W's +x is image-up instead, so a view from above
//! the table has the user's side at the top. Fails only if eye and target coincide.
std::expected<Eigen::Isometry3d, std::string> LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W);

//! Where p_W lands in the image, (u, v) in pixels; none if it is not in front of kNearDepth.
std::optional<Eigen::Vector2d> Project(const Camera& camera, const Eigen::Vector3d& p_W);

//! The ray through image point (u, v) as a direction in C scaled to unit depth (z_C = 1), so
//! a ray parameter is a depth.
Eigen::Vector3d PixelRay(const Intrinsics& intrinsics, double u, double v);

}  // namespace simrip::render
