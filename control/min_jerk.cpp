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
  if (start_.approach && end_.approach) target.approach = Slerp(*start_.approach, *end_.approach, s);
  return target;
}

}  // namespace simrip
