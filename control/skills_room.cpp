// SimRip — Skills' room among the objects around: hovers above their tops, the head turned or
// the gripper leant clear of them (control/head_room).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "control/format.hpp"
#include "control/procedures.hpp"

namespace simrip {

double Skills::HighestTop() const {
  double top = 0.0;
  for (const Standing& other : around_) top = std::max(top, other.top);
  return top;
}

double Skills::HangBelowGrasp() const {
  return holding_ ? holding_->grasp_height + holding_->size.z() / 2.0 : controller_.model().gripper.finger_size.z() / 2.0;
}

ReachTarget Skills::AboveTheTops(ReachTarget hover) const {
  // The target's point is tool_offset below the grasp point.
  const double least = HighestTop() + options_.above_tops + HangBelowGrasp() - hover.tool_offset;
  if (hover.position.z() >= least) return hover;
  ReachTarget high = hover;
  high.position.z() = least;
  return Reachable(high) ? high : hover;
}

std::expected<std::optional<Eigen::Vector3d>, std::string> Skills::HeadTurn(
    const Eigen::Vector3d& grasp, const std::function<bool(const Eigen::Vector3d&)>& usable) const {
  const ArmModel& m = controller_.model();
  const double bottom = HeadBottom(m, grasp.z());
  const Eigen::Vector2d at = grasp.head<2>();
  if (HeadGap(m, at, Eigen::Vector2d::UnitX(), bottom, around_) == std::numeric_limits<double>::infinity()) {
    return std::nullopt;
  }
  const auto in_w = [](const Eigen::Vector2d& closing) { return Eigen::Vector3d(closing.x(), closing.y(), 0.0); };
  const std::optional<Eigen::Vector2d> turn =
      RoomiestHeadTurn(m, at, bottom, around_, [&](const Eigen::Vector2d& closing) { return usable(in_w(closing)); });
  const double gap = turn ? HeadGap(m, at, *turn, bottom, around_) : -std::numeric_limits<double>::infinity();
  if (gap < options_.head_room) {
    return std::unexpected(
        turn ? Format("no room for the head: the tops beside it leave it %.1f cm at best", 100.0 * gap)
             : std::string("no room for the head: no turn of it the arm can take"));
  }
  return in_w(*turn);
}

std::optional<HandPose> Skills::Lean(const Eigen::Vector3d& point) const {
  const ArmModel& m = controller_.model();
  // Not what the fingertips come down on.
  std::vector<Standing> others;
  for (const Standing& other : around_) {
    const bool under = (point.head<2>() - other.footprint.centre).cwiseAbs().maxCoeff() <= other.footprint.size.maxCoeff() / 2.0;
    if (!under || other.top < point.z() - 0.01) others.push_back(other);
  }
  const double tip = m.gripper.finger_size.z() / 2.0;
  constexpr int kHeadings = 8;
  for (const double tilt : options_.lean_tilts) {
    for (int k = 0; k < kHeadings; ++k) {
      const double heading = 2.0 * std::numbers::pi * k / kHeadings;
      const Eigen::Vector3d toward(std::cos(heading), std::sin(heading), 0.0);
      // The gripper leans toward `heading`, its head away, the head's narrow side foremost.
      const HandPose pose{point, std::sin(tilt) * toward - std::cos(tilt) * Eigen::Vector3d::UnitZ(),
                          Eigen::Vector3d(-toward.y(), toward.x(), 0.0)};
      if (HandRoom(m, pose, others) < options_.head_room) continue;
      if (Reachable({point - options_.hover * pose.approach, pose.approach, pose.closing, tip}) &&
          Reachable({point, pose.approach, pose.closing, tip})) {
        return pose;
      }
    }
  }
  return std::nullopt;
}

}  // namespace simrip
