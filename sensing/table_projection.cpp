// SimRip — table-plane projection with the object's height accounted for.
#include "sensing/table_projection.hpp"

#include <cmath>
#include <numbers>

namespace simrip::sensing {
namespace {

//! Passes of height refinement: h is a few centimetres under a camera tens of centimetres up,
//! so each pass shrinks the height error by that ratio; three leave it far below a millimetre.
constexpr int kRefinements = 3;

//! A block's silhouette, seen along unit direction v, covers e²(|v_x| + |v_y| + |v_z|) for faces
//! along the axes; its yaw is unknown, so the horizontal part takes its mean over yaw,
//! (4/π)·sqrt(v_x² + v_y²).
double BlockAreaFactor(const Eigen::Vector3d& v_W) {
  return std::abs(v_W.z()) + 4.0 / std::numbers::pi * std::hypot(v_W.x(), v_W.y());
}

}  // namespace

std::optional<Eigen::Vector3d> PixelOnPlane(const render::Intrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
                                            double u, double v, double height) {
  const Eigen::Vector3d ray_W = X_WC.linear() * render::PixelRay(intrinsics, u, v);
  const Eigen::Vector3d eye_W = X_WC.translation();
  if (std::abs(ray_W.z()) < 1e-12) return std::nullopt;
  const double s = (height - eye_W.z()) / ray_W.z();  // a depth along the optical axis, as PixelRay is scaled
  if (s <= 0.0) return std::nullopt;
  return eye_W + s * ray_W;
}

std::optional<TableObject> ProjectToTable(const RegionFeatures& region, const render::Intrinsics& intrinsics,
                                          const Eigen::Isometry3d& X_WC) {
  const double u = region.region.centroid.x, v = region.region.centroid.y;
  const Eigen::Vector3d ray_C = render::PixelRay(intrinsics, u, v);
  const Eigen::Vector3d dir_W = (X_WC.linear() * ray_C).normalized();
  // A pixel off the axis by angle θ spans a solid angle smaller by cos³θ; with depth z_C that
  // makes the area across the line of sight A_px · z_C² · cos θ / (fx · fy).
  const double cos_theta = 1.0 / ray_C.norm();
  TableObject object;
  double height = 0.0;
  for (int pass = 0; pass < kRefinements; ++pass) {
    const auto p_W = PixelOnPlane(intrinsics, X_WC, u, v, height);
    if (!p_W) return std::nullopt;
    const double depth = (X_WC.inverse() * *p_W).z();
    const double area = region.region.area * depth * depth * cos_theta / (intrinsics.fx * intrinsics.fy);
    object.size = region.shape == Shape::kRound ? 2.0 * std::sqrt(area / std::numbers::pi)
                                                : std::sqrt(area / BlockAreaFactor(dir_W));
    height = object.size / 2.0;
  }
  const auto p_W = PixelOnPlane(intrinsics, X_WC, u, v, height);
  if (!p_W) return std::nullopt;
  object.p_WO = *p_W;
  return object;
}

}  // namespace simrip::sensing
