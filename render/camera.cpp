// SimRip — the renderer's pinhole camera.
#include "render/camera.hpp"

#include <cmath>

namespace simrip::render {

Intrinsics IntrinsicsFromHorizontalFov(int width, int height, double hfov) {
  // The image spans u in [-0.5, width - 0.5]: width / 2 pixels either side of cx.
  const double f = (width / 2.0) / std::tan(hfov / 2.0);
  return Intrinsics{width, height, f, f, (width - 1) / 2.0, (height - 1) / 2.0};
}

std::expected<Eigen::Isometry3d, std::string> LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d gaze = target_W - eye_W;
  if (!(gaze.norm() > 0.0)) return std::unexpected("LookAt: eye and target coincide");
  const Eigen::Vector3d z_C = gaze.normalized();
  Eigen::Vector3d right = z_C.cross(Eigen::Vector3d::UnitZ());
  // Within about 0.06 degrees of vertical the cross product is too short to trust.
  if (right.norm() < 1e-3) right = z_C.cross(Eigen::Vector3d::UnitX());
  const Eigen::Vector3d x_C = right.normalized();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x_C;
  X_WC.linear().col(1) = z_C.cross(x_C);  // image-down
  X_WC.linear().col(2) = z_C;
  X_WC.translation() = eye_W;
  return X_WC;
}

std::optional<Eigen::Vector2d> Project(const Camera& camera, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = camera.X_WC.inverse(Eigen::Isometry) * p_W;
  if (!(p_C.z() >= kNearDepth)) return std::nullopt;
  const Intrinsics& k = camera.intrinsics;
  return Eigen::Vector2d(k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy);
}

Eigen::Vector3d PixelRay(const Intrinsics& intrinsics, double u, double v) {
  return {(u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, 1.0};
}

}  // namespace simrip::render
