// SimRip — minimum-jerk interpolation of points and directions.
#include "control/min_jerk.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace simrip {
namespace {

Eigen::Vector3d Slerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(a, b);
  return Eigen::Quaterniond::Identity().slerp(s, turn) * a;
}

//! The hand's orientation as the rotation whose columns are the approach axis, the closing
//! axis (made perpendicular to it) and their cross product.
Eigen::Quaterniond HandFrame(const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Eigen::Matrix3d R;
  R.col(0) = approach;
  R.col(1) = (closing - closing.dot(approach) * approach).normalized();
  R.col(2) = R.col(0).cross(R.col(1));
  return Eigen::Quaterniond(R);
}

}  // namespace

double MinJerk(double t, double duration) {
  if (duration <= 0.0) return 1.0;
  const double x = std::clamp(t / duration, 0.0, 1.0);
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

CartesianPath::CartesianPath(const ReachTarget& start, const ReachTarget& end, double duration)
    : start_(start), end_(end), duration_(duration) {}

ReachTarget CartesianPath::At(double t) const {
  const double s = MinJerk(t, duration_);
  ReachTarget target = end_;
  target.position = start_.position + s * (end_.position - start_.position);
  if (start_.approach && end_.approach && start_.closing_axis && end_.closing_axis) {
    // The whole hand turns, so the fingers' roll changes along the path, not at its start. The
    // fingers are symmetric: the end's closing axis is taken with the sign nearer the start's.
    const Eigen::Vector3d& from = *start_.closing_axis;
    const Eigen::Vector3d to = from.dot(*end_.closing_axis) >= 0 ? *end_.closing_axis : Eigen::Vector3d(-*end_.closing_axis);
    const Eigen::Quaterniond hand =
        HandFrame(*start_.approach, from).slerp(s, HandFrame(*end_.approach, to));
    target.approach = hand * Eigen::Vector3d::UnitX();
    target.closing_axis = hand * Eigen::Vector3d::UnitY();
  } else if (start_.approach && end_.approach) {
    target.approach = Slerp(*start_.approach, *end_.approach, s);
  }
  return target;
}

}  // namespace simrip
