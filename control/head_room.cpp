// SimRip — the head's outline against the tops around it, by separating axes; the whole
// hand's room, by points on the faces of its head and fingers.
#include "control/head_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace simrip {
namespace {

constexpr int kTurns = 12;  //!< 15° apart: a box turned 180° is the same box
constexpr double kSampleStep = 0.005;  //!< m between the points HandRoom tries on a face

//! How far apart two rectangles lie along unit direction `n`: each spans its centre's
//! projection plus or minus the sum of its half extents' projections.
double SeparationAlong(const Eigen::Vector2d& n, const Eigen::Vector2d& head_centre, const Eigen::Vector2d& u,
                       const Eigen::Vector2d& v, const Eigen::Vector2d& half_head, const Footprint& other) {
  const double head_reach = half_head.x() * std::abs(u.dot(n)) + half_head.y() * std::abs(v.dot(n));
  const double other_reach = other.size.x() / 2.0 * std::abs(n.x()) + other.size.y() / 2.0 * std::abs(n.y());
  return std::abs((other.centre - head_centre).dot(n)) - head_reach - other_reach;
}

//! The signed distance from `p` to an upright box from the table to `other`'s top.
double RoomFrom(const Eigen::Vector3d& p, const Standing& other) {
  const Eigen::Vector3d centre(other.footprint.centre.x(), other.footprint.centre.y(), other.top / 2.0);
  const Eigen::Vector3d half(other.footprint.size.x() / 2.0, other.footprint.size.y() / 2.0, other.top / 2.0);
  const Eigen::Vector3d out = (p - centre).cwiseAbs() - half;
  return out.maxCoeff() <= 0.0 ? out.maxCoeff() : out.cwiseMax(0.0).norm();
}

//! The least room between the faces of a box (`centre`, axes the columns of `axes`, full
//! sizes `size` along them) and the objects of `around`.
double BoxRoom(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes, const Eigen::Vector3d& size,
               std::span<const Standing> around) {
  double least = std::numeric_limits<double>::infinity();
  for (int normal = 0; normal < 3; ++normal) {
    const int u = (normal + 1) % 3, v = (normal + 2) % 3;
    const int nu = static_cast<int>(std::ceil(size[u] / kSampleStep)), nv = static_cast<int>(std::ceil(size[v] / kSampleStep));
    for (const double side : {-0.5, 0.5}) {
      for (int i = 0; i <= nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
          Eigen::Vector3d local = Eigen::Vector3d::Zero();
          local[normal] = side * size[normal];
          local[u] = (static_cast<double>(i) / nu - 0.5) * size[u];
          local[v] = (static_cast<double>(j) / nv - 0.5) * size[v];
          const Eigen::Vector3d p = centre + axes * local;
          for (const Standing& other : around) least = std::min(least, RoomFrom(p, other));
        }
      }
    }
  }
  return least;
}

}  // namespace

double HandRoom(const ArmModel& model, const HandPose& hand, std::span<const Standing> around) {
  const Eigen::Vector3d z = hand.approach.normalized();
  const Eigen::Vector3d y = hand.closing.normalized();
  Eigen::Matrix3d axes;
  axes << y.cross(z), y, z;  // the head frame's: the gaze, the closing axis, the approach
  const Eigen::Vector3d grasp = hand.tips - model.gripper.finger_size.z() / 2.0 * z;
  const Eigen::Vector3d head = grasp - model.GraspOffset() * z;
  const GripperSpec& g = model.gripper;
  const Eigen::Vector3d fingers(g.finger_size.x(), 2.0 * g.finger_size.y(), g.finger_size.z());  // closed together
  return std::min(BoxRoom(head, axes, model.head_size, around), BoxRoom(grasp, axes, fingers, around));
}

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
