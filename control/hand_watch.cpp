#include "control/hand_watch.hpp"

#include <algorithm>

namespace simrip {

void HandWatch::See(const HandNews& news) {
  if (news.seen) {
    hand_ = HandZone{news.seen->centre, std::clamp(news.seen->radius, options_.least_radius, options_.most_radius)};
    frames_without_ = frames_unseen_ = 0;
    return;
  }
  if (!hand_) return;
  const auto at = [&](double z) { return Eigen::Vector3d(hand_->centre.x(), hand_->centre.y(), z); };
  const bool place_in_view = news.in_view && news.in_view(at(options_.low)) && news.in_view(at(options_.high));
  frames_without_ = place_in_view ? frames_without_ + 1 : 0;
  ++frames_unseen_;
  if (frames_without_ >= options_.frames_to_forget || frames_unseen_ >= options_.unseen_frames_to_forget) hand_.reset();
}

bool HandWatch::InTheWay(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  if (!hand_) return false;
  // The part of the way below the ceiling, as the share [lo, hi] of the way from `from`.
  double lo = 0.0, hi = 1.0;
  const double rise = to.z() - from.z();
  if (rise == 0.0) {
    if (from.z() >= options_.ceiling) return false;
  } else {
    const double at_ceiling = (options_.ceiling - from.z()) / rise;
    if (rise > 0.0) hi = std::min(hi, at_ceiling);
    else lo = std::max(lo, at_ceiling);
    if (lo > hi) return false;
  }
  const Eigen::Vector2d a = from.head<2>() + lo * (to - from).head<2>();
  const Eigen::Vector2d b = from.head<2>() + hi * (to - from).head<2>();
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((hand_->centre - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - hand_->centre).norm() < hand_->radius + options_.clearance;
}

}  // namespace simrip
