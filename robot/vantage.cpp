// SimRip — vantages tried in a fixed order, so the same question gets the same answer.
#include "robot/vantage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/kinematics.hpp"

namespace simrip {

Eigen::Vector3d VantageEye(const ArmModel& model, const Eigen::Vector3d& point_W, double height, double tilt) {
  Eigen::Vector3d out = point_W - model.base;
  out.z() = 0.0;
  out = out.norm() > 1e-9 ? out.normalized() : Eigen::Vector3d::UnitX();
  const double drop = height - point_W.z();
  return point_W + Eigen::Vector3d(0.0, 0.0, drop) - drop * std::tan(tilt) * out;
}

Vantage SolveVantage(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& seed,
                     const VantageOptions& options) {
  const IkResult turn = SolveLookAt(model, point_W, seed);
  if (turn.ok()) {
    const Eigen::Isometry3d X_WC = ForwardKinematics(model, turn.q).X_WC;
    const double off_vertical = std::acos(std::clamp(-X_WC.linear().col(2).z(), -1.0, 1.0));
    const double lowest = *std::min_element(options.heights.begin(), options.heights.end());
    if (X_WC.translation().z() >= lowest && off_vertical <= options.turn_off_vertical) return {turn, X_WC.translation(), true};
  }
  JointVector nearest = seed;
  double nearest_error = std::numeric_limits<double>::infinity();
  for (double tilt : options.tilts) {
    for (double height : options.heights) {
      const Eigen::Vector3d eye = VantageEye(model, point_W, height, tilt);
      const IkResult r = SolveView(model, eye, point_W, seed, options.ik);
      if (r.ok()) return {r, eye, true};
      if (r.position_error < nearest_error) {
        nearest = r.q;
        nearest_error = r.position_error;
      }
    }
  }
  IkResult turned = SolveLookAt(model, point_W, nearest, options.ik);
  if (!turned.ok()) turned = SolveLookAt(model, point_W, seed);
  return {turned, ForwardKinematics(model, turned.q).X_WC.translation(), false};
}

bool JointPathClear(const ArmModel& model, const JointVector& from, const JointVector& to, double clearance) {
  const double floor = std::min({clearance, LowestPoint(model, from), LowestPoint(model, to)});
  constexpr int kSamples = 50;
  for (int i = 1; i < kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    if (LowestPoint(model, from + s * (to - from)) < floor - 1e-6) return false;
  }
  return true;
}

}  // namespace simrip
