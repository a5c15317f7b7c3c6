// SimRip — test helpers on plant truth: the true camera pose, whether a point is in its view
// (the arm model's horizontal FOV, a 4:3 image), and whether a segment passes through a box.
#pragma once

#include <algorithm>
#include <cmath>

#include "plant/plant.hpp"

namespace simrip::testing {

inline Eigen::Isometry3d TrueCamera(const Plant& plant) {
  return PlantTruth(plant).camera_pose();
}

inline bool InView(const Plant& plant, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = TrueCamera(plant).inverse() * p_W;
  const double half_x = std::tan(plant.config().arm.camera.horizontal_fov / 2.0);
  const double half_y = half_x * 3.0 / 4.0;
  return p_C.z() > 0.0 && std::abs(p_C.x()) < half_x * p_C.z() && std::abs(p_C.y()) < half_y * p_C.z();
}

//! Whether the segment a→b crosses the box of full `size` at pose X_WB (slab test).
inline bool SegmentHitsBox(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, const Eigen::Isometry3d& X_WB,
                           const Eigen::Vector3d& size) {
  const Eigen::Vector3d a = X_WB.inverse() * a_W, d = X_WB.inverse() * b_W - a;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double h = size[i] / 2.0;
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(a[i]) > h) return false;
      continue;
    }
    double t0 = (-h - a[i]) / d[i], t1 = (h - a[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace simrip::testing
