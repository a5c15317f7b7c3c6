// SimRip — minimum-jerk profiles: the smooth start-to-end motion of a gesture's target point.
#pragma once

#include <Eigen/Core>

#include "robot/inverse_kinematics.hpp"

namespace simrip {

//! s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ = t/duration clamped to [0, 1]: zero velocity and
//! acceleration at both ends.
double MinJerk(double t, double duration);

//! A target point (and approach direction) moving with minimum jerk from start to end.
class CartesianPath {
 public:
  CartesianPath(const ReachTarget& start, const ReachTarget& end, double duration);

  ReachTarget At(double t) const;
  double duration() const { return duration_; }
  const ReachTarget& end() const { return end_; }

 private:
  ReachTarget start_, end_;
  double duration_;
};

}  // namespace simrip
