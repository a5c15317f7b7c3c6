// SimRip — screen rectangles of bounding boxes.
#include "render/screen_rect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simrip::render {

std::optional<PixelRect> ScreenRect(const BoxCorners& corners_C, const Intrinsics& k) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double u_min = kInf, u_max = -kInf, v_min = kInf, v_max = -kInf;
  const auto include = [&](const Eigen::Vector3d& p) {
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  };
  // The box cut by the near plane is convex; its vertices are the corners in front and the
  // points where edges cross the plane, and its projection is the hull of theirs.
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d& a = corners_C[i];
    const bool a_front = a.z() >= kNearDepth;
    if (a_front) include(a);
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      const Eigen::Vector3d& b = corners_C[i | bit];
      if (a_front == (b.z() >= kNearDepth)) continue;
      Eigen::Vector3d cut = a + (kNearDepth - a.z()) / (b.z() - a.z()) * (b - a);
      cut.z() = kNearDepth;  // exactly on the plane, whatever the rounding above
      include(cut);
    }
  }
  if (!(u_min <= u_max)) return std::nullopt;  // nothing in front
  // Widen to whole pixels, clamp in double before converting: projections can be huge.
  const double col0 = std::max(0.0, std::floor(u_min)), col1 = std::min(k.width - 1.0, std::ceil(u_max));
  const double row0 = std::max(0.0, std::floor(v_min)), row1 = std::min(k.height - 1.0, std::ceil(v_max));
  if (col0 > col1 || row0 > row1) return std::nullopt;
  return PixelRect{static_cast<int>(col0), static_cast<int>(col1), static_cast<int>(row0), static_cast<int>(row1)};
}

}  // namespace simrip::render
