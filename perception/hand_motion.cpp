#include "perception/hand_motion.hpp"

#include <array>

#include "sensing/table_projection.hpp"

namespace simrip {
namespace {

enum Side { kTop, kBottom, kLeft, kRight };

bool Cut(const cv::Rect& box, const render::Intrinsics& k, Side side) {
  switch (side) {
    case kTop: return box.y <= 0;
    case kBottom: return box.y + box.height >= k.height;
    case kLeft: return box.x <= 0;
    case kRight: return box.x + box.width >= k.width;
  }
  return true;
}

std::optional<Eigen::Vector3d> SideOnPlane(const HandSighting& s, Side side) {
  const cv::Rect& b = s.hand.box;
  const double mid_u = b.x + (b.width - 1) / 2.0, mid_v = b.y + (b.height - 1) / 2.0;
  const double u = side == kLeft ? b.x : side == kRight ? b.x + b.width - 1 : mid_u;
  const double v = side == kTop ? b.y : side == kBottom ? b.y + b.height - 1 : mid_v;
  return sensing::PixelOnPlane(s.camera.intrinsics, s.camera.X_WC, u, v, kHandHeight);
}

Eigen::Vector3d Flat(Eigen::Vector3d v) {
  v.z() = 0.0;
  return v;
}

}  // namespace

std::optional<Eigen::Vector3d> HandShift(const HandSighting& before, const HandSighting& now) {
  const auto& k = now.camera.intrinsics;
  if (!TouchesImageBorder(before.hand.box, k) && !TouchesImageBorder(now.hand.box, k)) return Flat(now.hand.p_W - before.hand.p_W);
  // The side opposite a cut one is the informative one, so sides are tried in opposite pairs.
  for (const Side side : std::array{kBottom, kTop, kRight, kLeft}) {
    if (Cut(before.hand.box, k, side) || Cut(now.hand.box, k, side)) continue;
    const auto from = SideOnPlane(before, side), to = SideOnPlane(now, side);
    if (from && to) return Flat(*to - *from);
  }
  return std::nullopt;
}

}  // namespace simrip
