// SimRip — the head's outline against the tops around it, by separating axes.
#include "control/head_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace simrip {
namespace {

constexpr int kTurns = 12;  //!< 15° apart: a box turned 180° is the same box

//! How far apart two rectangles lie along unit direction `n`: each spans its centre's
//! projection plus or minus the sum of its half extents' projections.
double SeparationAlong(const Eigen::Vector2d& n, const Eigen::Vector2d& head_centre, const Eigen::Vector2d& u,
                       const Eigen::Vector2d& v, const Eigen::Vector2d& half_head, const Footprint& other) {
  const double head_reach = half_head.x() * std::abs(u.dot(n)) + half_head.y() * std::abs(v.dot(n));
  const double other_reach = other.size.x() / 2.0 * std::abs(n.x()) + other.size.y() / 2.0 * std::abs(n.y());
  return std::abs((other.centre - head_centre).dot(n)) - head_reach - other_reach;
}

}  // namespace

double HeadGap(const ArmModel& model, const Eigen::Vector2d& grasp_xy, const Eigen::Vector2d& closing,
               double head_bottom, std::span<const Standing> around) {
  const Eigen::Vector2d u = closing.normalized();
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d half_head(model.head_size.y() / 2.0, model.head_size.x() / 2.0);  // along u, along v
  double least = std::numeric_limits<double>::infinity();
  for (const Standing& other : around) {
    if (other.top < head_bottom - kHeadSlack) continue;
    double gap = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& n : {u, v, Eigen::Vector2d(Eigen::Vector2d::UnitX()), Eigen::Vector2d(Eigen::Vector2d::UnitY())}) {
      gap = std::max(gap, SeparationAlong(n, grasp_xy, u, v, half_head, other.footprint));
    }
    least = std::min(least, gap);
  }
  return least;
}

std::optional<Eigen::Vector2d> RoomiestHeadTurn(const ArmModel& model, const Eigen::Vector2d& grasp_xy,
                                                double head_bottom, std::span<const Standing> around,
                                                const std::function<bool(const Eigen::Vector2d&)>& usable) {
  std::optional<Eigen::Vector2d> best;
  double best_gap = -std::numeric_limits<double>::infinity();
  for (int turn = 0; turn < kTurns; ++turn) {
    const double angle = turn * std::numbers::pi / kTurns;
    const Eigen::Vector2d closing(std::cos(angle), std::sin(angle));
    const double gap = HeadGap(model, grasp_xy, closing, head_bottom, around);
    if (gap > best_gap && usable(closing)) {
      best = closing;
      best_gap = gap;
    }
  }
  return best;
}

}  // namespace simrip
