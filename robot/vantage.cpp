// SimRip — vantages tried in a fixed order, so the same question gets the same answer.
#include "robot/vantage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "robot/kinematics.hpp"

namespace simrip {

namespace {

//! Horizontal and of unit length, from the base toward `point_W`.
Eigen::Vector3d OutFromBase(const ArmModel& model, const Eigen::Vector3d& point_W) {
  Eigen::Vector3d out = point_W - model.base;
  out.z() = 0.0;
  return out.norm() > 1e-9 ? out.normalized() : Eigen::Vector3d::UnitX();
}

//! Whether the head turned to `q` already sees `point_W` from above, as `options` require.
bool TurnSeesFromAbove(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& q,
                       const VantageOptions& options) {
  const Eigen::Isometry3d X_WC = ForwardKinematics(model, q).X_WC;
  const Eigen::Vector3d axis = X_WC.linear().col(2);
  const double off_vertical = std::acos(std::clamp(-axis.z(), -1.0, 1.0));
  const double height = X_WC.translation().z();
  const double lowest = *std::min_element(options.heights.begin(), options.heights.end());
  const Eigen::Vector3d out = OutFromBase(model, point_W);
  const Eigen::Vector3d camera_out = OutFromBase(model, X_WC.translation());
  return height >= lowest && height <= options.turn_highest && off_vertical <= options.turn_off_vertical &&
         camera_out.dot(out) >= std::cos(options.turn_round_most) && axis.dot(out) >= -std::sin(options.turn_back_most);
}

}  // namespace

Eigen::Vector3d VantageEye(const ArmModel& model, const Eigen::Vector3d& point_W, double height, double tilt) {
  const Eigen::Vector3d out = OutFromBase(model, point_W);
  const double drop = height - point_W.z();
  return point_W + Eigen::Vector3d(0.0, 0.0, drop) - drop * std::tan(tilt) * out;
}

Vantage SolveVantage(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& seed,
                     const VantageOptions& options) {
  const IkResult turn = SolveLookAt(model, point_W, seed);
  if (turn.ok() && Comfortable(model, turn.q) && TurnSeesFromAbove(model, point_W, turn.q, options)) {
    return {turn, ForwardKinematics(model, turn.q).X_WC.translation(), true};
  }
  JointVector nearest = seed;
  double nearest_error = std::numeric_limits<double>::infinity();
  // A vantage the arm takes only leant back over its base, or with its elbow bent down, is
  // kept for want of a comfortable one at any height and tilt: the joint path there from a
  // comfortable pose swings the arm round behind the base and low over the table (from a put
  // at (0.10, 0.38) the arm swept to 0.70 m behind the post and its head to 5 cm off the table).
  std::optional<Vantage> uncomfortable;
  for (double tilt : options.tilts) {
    for (double height : options.heights) {
      const Eigen::Vector3d eye = VantageEye(model, point_W, height, tilt);
      const IkResult r = SolveView(model, eye, point_W, seed, options.ik);
      if (r.ok() && Comfortable(model, r.q)) return {r, eye, true};
      if (r.ok() && !uncomfortable) uncomfortable = Vantage{r, eye, true};
      if (r.position_error < nearest_error) {
        nearest = r.q;
        nearest_error = r.position_error;
      }
    }
  }
  if (uncomfortable) return *uncomfortable;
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
