// SimRip — damped least squares on a 6-row task: position, then the rotation that would
// align the chosen axes (its component about an unconstrained axis is projected away).
#include "robot/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "robot/kinematics.hpp"

namespace simrip {
namespace {

using Matrix67 = Eigen::Matrix<double, 6, kArmJoints>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct Task {
  Vector6 error = Vector6::Zero();  //!< rows 0..2 metres, 3..5 radians (unweighted)
  Matrix67 J = Matrix67::Zero();
  double position_error = 0.0;
  double angle_error = 0.0;
  //! Each joint's scale in the least-squares step (a larger one moves more readily).
  JointVector step_scale = JointVector::Ones();
};

//! A reach that fixes the fingers' closing axis turns them with the hand's own roll (joint 6)
//! before the arm's: with every joint alike the arm's rolls took a share of each turn and
//! kept it, a twist the posture pull could not undo later.
const JointVector kHandRollFirst = (JointVector() << 1, 1, 1, 1, 1, 1, 3).finished();

using TaskFn = std::function<Task(const JointVector&)>;

//! Rotation that takes `from` onto `to` (both unit), as an axis times angle.
Eigen::Vector3d AlignmentRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d c = from.cross(to);
  const double s = c.norm();
  const double angle = std::atan2(s, from.dot(to));
  if (s < 1e-12) {
    if (angle < 1e-6) return Eigen::Vector3d::Zero();
    return from.unitOrthogonal() * angle;  // opposite: any perpendicular axis turns it round
  }
  return c / s * angle;
}

//! The fingers are symmetric: they may close along either sign of `axis`. The nearer sign,
//! unless the two are about as far (the fingers turning a quarter round): then the one the
//! hand's own roll reaches nearer its zero, which keeps it inside its limits, where taking the
//! other had the arm twist its other rolls to make up what the hand's could not.
Eigen::Vector3d NearerClosingSign(const ArmFrames& f, const JointVector& q, const Eigen::Vector3d& axis) {
  constexpr double kAboutAsFar = 0.5;  // |cos| below this: 60 to 120 degrees off
  const double along = f.closing_axis().dot(axis);
  if (std::abs(along) >= kAboutAsFar) return along >= 0.0 ? axis : Eigen::Vector3d(-axis);
  const Eigen::Vector3d& hand_roll = f.axis_W[kArmJoints - 1];
  const auto roll_after = [&](const Eigen::Vector3d& want) {
    return std::abs(q[kArmJoints - 1] + AlignmentRotation(f.closing_axis(), want).dot(hand_roll));
  };
  return roll_after(axis) <= roll_after(-axis) ? axis : Eigen::Vector3d(-axis);
}

Task ReachTask(const ArmModel& model, const ReachTarget& target, const JointVector& q) {
  const ArmFrames f = ForwardKinematics(model, q);
  Task t;
  const Eigen::Vector3d tool = f.grasp_W + target.tool_offset * f.approach();
  t.J = PointJacobian(f, tool);
  t.error.head<3>() = target.position - tool;
  t.position_error = t.error.head<3>().norm();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (target.approach) w += AlignmentRotation(f.approach(), *target.approach);
  if (target.closing_axis) {
    w += AlignmentRotation(f.closing_axis(), NearerClosingSign(f, q, *target.closing_axis));
    t.step_scale = kHandRollFirst;
  }
  if (target.approach && !target.closing_axis) {
    // Turning about the approach axis changes nothing asked for: leave that freedom free.
    const Eigen::Vector3d a = f.approach();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
    t.J.bottomRows<3>() = P * t.J.bottomRows<3>();
    w = P * w;
  } else if (!target.approach && !target.closing_axis) {
    t.J.bottomRows<3>().setZero();
  }
  t.error.tail<3>() = w;
  t.angle_error = w.norm();
  return t;
}

Task GazeTask(const ArmModel& model, const Eigen::Vector3d& point, const JointVector& q) {
  const ArmFrames f = ForwardKinematics(model, q);
  Task t;
  const Eigen::Vector3d to = (point - f.X_WH.translation()).normalized();
  const Eigen::Vector3d gaze = f.gaze();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - gaze * gaze.transpose();
  t.J.bottomRows<3>() = P * PointJacobian(f, f.X_WH.translation()).bottomRows<3>();
  t.error.tail<3>() = P * AlignmentRotation(gaze, to);
  t.angle_error = std::acos(std::clamp(gaze.dot(to), -1.0, 1.0));
  return t;
}

//! The camera's origin onto `eye`, its optical axis along `look` (unit); the roll about the
//! axis is free, as in GazeTask.
Task ViewTask(const ArmModel& model, const Eigen::Vector3d& eye, const Eigen::Vector3d& look, const JointVector& q) {
  const ArmFrames f = ForwardKinematics(model, q);
  Task t;
  const Eigen::Vector3d camera = f.X_WC.translation();
  const Eigen::Vector3d gaze = f.gaze();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - gaze * gaze.transpose();
  t.J = PointJacobian(f, camera);
  t.J.bottomRows<3>() = P * t.J.bottomRows<3>();
  t.error.head<3>() = eye - camera;
  t.error.tail<3>() = P * AlignmentRotation(gaze, look);
  t.position_error = t.error.head<3>().norm();
  t.angle_error = std::acos(std::clamp(gaze.dot(look), -1.0, 1.0));
  return t;
}

bool Converged(const Task& t, const IkOptions& o) {
  return t.position_error <= o.position_tolerance && t.angle_error <= o.angle_tolerance;
}

bool AboveTable(const ArmModel& model, const JointVector& q, double min_height) {
  return LowestPoint(model, q) >= min_height;
}

double Cost(const Task& t, const IkOptions& o) { return t.position_error + o.angle_weight * t.angle_error; }

//! A step toward the rolls at zero (an unrolled arm bends in one plane, as a person's
//! reaching arm does) and away from an elbow bent downward (toward the table, its links under
//! the head camera, where the vision took them for grey tokens), projected onto the null space
//! of the task's Jacobian `J` exactly (a damped projection would leak into the task and hold
//! the tool off its target).
JointVector NullSpacePull(const Matrix67& J, const JointVector& q, double step) {
  JointVector pull = JointVector::Zero();
  for (int i = 2; i < kArmJoints; i += 2) pull[i] = std::clamp(-q[i], -step, step);
  pull[3] = std::clamp(-q[3], 0.0, step);
  const Eigen::JacobiSVD<Matrix67> svd(J, Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  for (int i = 0; i < sigma.size(); ++i) {
    if (sigma[i] <= 1e-9 * sigma[0]) break;  // the rows the task does not constrain are zero
    const JointVector v = svd.matrixV().col(i);
    pull -= v.dot(pull) * v;
  }
  return pull;
}

//! One damped least-squares step for the joints `free` leaves movable (the others' columns zeroed).
JointVector DampedStep(const Task& t, const JointVector& free, const IkOptions& o) {
  const JointVector scale = t.step_scale.cwiseProduct(free);
  Matrix67 J = t.J * scale.asDiagonal();
  Vector6 e = t.error;
  J.bottomRows<3>() *= o.angle_weight;
  e.tail<3>() *= o.angle_weight;
  const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + o.damping * o.damping * Eigen::Matrix<double, 6, 6>::Identity();
  return scale.asDiagonal() * (J.transpose() * A.ldlt().solve(e));
}

//! Damped least squares from `q`; returns the configuration reached and its task. A joint the
//! step would drive past its limit is held at the limit and the step taken again without it,
//! so the other joints make up its share: clamping alone left the descent pushing into the
//! limit, stalled a millimetre or more short of targets the arm can reach.
std::pair<JointVector, Task> Descend(const ArmModel& model, const TaskFn& task, JointVector q, int iterations,
                                     const IkOptions& o) {
  Task t = task(q);
  for (int it = 0; it < iterations && !Converged(t, o); ++it) {
    JointVector free = JointVector::Ones();
    JointVector dq = DampedStep(t, free, o);
    for (int i = 0; i < kArmJoints; ++i) {
      const JointSpec& joint = model.joints[i];
      if ((q[i] + dq[i] > joint.max_angle && q[i] >= joint.max_angle - 1e-9) ||
          (q[i] + dq[i] < joint.min_angle && q[i] <= joint.min_angle + 1e-9)) {
        free[i] = 0.0;
      }
    }
    if (free.sum() < kArmJoints) dq = DampedStep(t, free, o);
    if (o.posture_step > 0.0) dq += NullSpacePull(t.J, q, o.posture_step);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > 0.3) dq *= 0.3 / biggest;  // long steps overshoot where the arm is curved
    q = model.Clamp(q + dq);
    t = task(q);
  }
  return {q, t};
}

//! A guess from the arm seen as three segments in the vertical plane through the target,
//! rolls at zero: shoulder to joint 3, joint 3 to joint 5, joint 5 to the grasp point.
JointVector PlanarGuess(const ArmModel& model, const ReachTarget& target, bool elbow_up) {
  const Eigen::Vector3d from_base = target.position - model.base;
  const double yaw = std::atan2(from_base.y(), from_base.x());
  const Eigen::Vector3d out(std::cos(yaw), std::sin(yaw), 0.0);
  const auto& l = model.links;
  const double a = l[1].length + l[2].length;
  const double b = l[3].length + l[4].length;
  const double c = l[5].length + l[6].length + model.head_size.z() / 2.0 + model.GraspOffset();
  const Eigen::Vector3d approach = target.approach.value_or(Eigen::Vector3d(0, 0, -1));
  const double tool = std::atan2(approach.dot(out), approach.z());  // pitch sum that points the tool
  const Eigen::Vector2d grasp(from_base.dot(out), from_base.z() - l[0].length);
  const Eigen::Vector2d wrist = grasp - c * Eigen::Vector2d(std::sin(tool), std::cos(tool));
  const double d = std::clamp(wrist.norm(), std::abs(a - b) + 1e-6, a + b - 1e-6);
  const double inner = std::acos(std::clamp((a * a + b * b - d * d) / (2 * a * b), -1.0, 1.0));
  const double offset = std::acos(std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0));
  const double toward = std::atan2(wrist.x(), wrist.y());
  JointVector q = JointVector::Zero();
  q[0] = yaw;
  q[1] = elbow_up ? toward - offset : toward + offset;
  q[3] = elbow_up ? M_PI - inner : inner - M_PI;
  q[5] = tool - q[1] - q[3];
  q[5] = std::remainder(q[5], 2 * M_PI);
  return model.Clamp(q);
}

IkResult Finish(const JointVector& q, const Task& t, IkStatus status) {
  return {status, q, t.position_error, t.angle_error};
}

IkResult Solve(const ArmModel& model, const TaskFn& task, const std::vector<JointVector>& seeds, const IkOptions& o) {
  // Fixed restarts (a fixed generator seed), so the same question gets the same answer.
  std::mt19937_64 rng(0x5eed);
  JointVector best_q = model.Clamp(seeds.front());
  Task best = task(best_q);
  double best_cost = Cost(best, o);
  const int starts = static_cast<int>(seeds.size()) + o.restarts;
  std::optional<std::pair<JointVector, Task>> uncomfortable;  // solved, but only so
  for (int start = 0; start < starts; ++start) {
    JointVector q0 = model.Clamp(seeds[std::min<std::size_t>(start, seeds.size() - 1)]);
    if (start >= static_cast<int>(seeds.size())) {
      for (int i = 0; i < kArmJoints; ++i) {
        // Restarts near the middle of each range, where arms rarely fold under the table, the
        // shoulder leaning forward and the rolls moderate, so the arm does not flip over its base.
        const JointSpec& joint = model.joints[i];
        const double low = i == 1 ? 0.0 : (i % 2 == 0 && i > 0 ? 0.3 : 0.6) * joint.min_angle;
        const double high = (i % 2 == 0 && i > 0 ? 0.3 : 0.6) * joint.max_angle;
        q0[i] = std::uniform_real_distribution<double>(low, high)(rng);
      }
    }
    auto [q, t] = Descend(model, task, q0, o.max_iterations, o);
    const bool valid = AboveTable(model, q, o.min_height);
    if (Converged(t, o) && valid) {
      if (Comfortable(model, q)) return Finish(q, t, IkStatus::kSolved);
      if (!uncomfortable) uncomfortable = {q, t};
    }
    if (valid && Cost(t, o) < best_cost) {
      best_q = q;
      best = t;
      best_cost = Cost(t, o);
    }
  }
  if (uncomfortable) return Finish(uncomfortable->first, uncomfortable->second, IkStatus::kSolved);
  const bool close_enough = best.position_error <= o.accept_position && best.angle_error <= o.accept_angle;
  return Finish(best_q, best, close_enough ? IkStatus::kSolved : IkStatus::kNoSolutionWithinLimits);
}

//! The distance from the shoulder (joint 1) to the point the upper arm and forearm must span,
//! and the least and most they span. Links 1-2 and 3-4 are each collinear, so that span
//! depends on the elbow (joint 3) alone: d² = a² + b² + 2ab·cos q3. With an approach, links 5
//! and 6, the head and the fingers hang along it from joint 5, which is the point spanned;
//! without one, they may fold any way, and only the straight arm bounds the grasp point.
struct Span {
  double distance = 0.0;
  double nearest = 0.0;
  double farthest = 0.0;
  double hand = 0.0;  //!< joint 5 to the tool point, when the approach is given; else 0
};

Span SpanFor(const ArmModel& model, const ReachTarget& target) {
  const auto& l = model.links;
  const double a = l[1].length + l[2].length, b = l[3].length + l[4].length;
  const double hand = l[5].length + l[6].length + model.head_size.z() / 2.0 + model.GraspOffset();
  const Eigen::Vector3d shoulder = model.base + Eigen::Vector3d(0.0, 0.0, l[0].length);
  if (!target.approach) return {(target.position - shoulder).norm(), 0.0, a + b + hand, 0.0};
  const Eigen::Vector3d wrist = target.position - (hand + target.tool_offset) * target.approach->normalized();
  const double fold = std::max(-model.joints[3].min_angle, model.joints[3].max_angle);
  const double nearest = std::sqrt(std::max(0.0, a * a + b * b + 2.0 * a * b * std::cos(std::min(fold, M_PI))));
  return {(wrist - shoulder).norm(), nearest, a + b, hand + target.tool_offset};
}

//! kOutOfReach or kTooNear when no configuration can span `target`, else nothing. Within what
//! the acceptance allows of a bound (accept_position, and the hand turned through accept_angle)
//! the search goes on: its best may count as solved.
std::optional<IkResult> Unspanned(const ArmModel& model, const ReachTarget& target, const JointVector& seed,
                                  const IkOptions& o) {
  const Span span = SpanFor(model, target);
  const double slack = o.accept_position + span.hand * std::sin(o.accept_angle);
  if (span.distance <= span.farthest + slack && span.distance >= span.nearest - slack) return std::nullopt;
  IkResult result;
  const bool far = span.distance > span.farthest;
  result.status = far ? IkStatus::kOutOfReach : IkStatus::kTooNear;
  result.q = model.Clamp(seed);
  result.position_error = far ? span.distance - span.farthest : span.nearest - span.distance;
  return result;
}

}  // namespace

bool Comfortable(const ArmModel& model, const JointVector& q) {
  constexpr double kOffLimits = 0.05;  // rad
  if (q[3] < -kOffLimits || std::abs(q[0]) > M_PI / 2.0 || !ElbowClear(model, q)) return false;
  for (int i = 0; i < kArmJoints; ++i) {
    if (q[i] < model.joints[i].min_angle + kOffLimits || q[i] > model.joints[i].max_angle - kOffLimits) return false;
  }
  return true;
}


double LowestPoint(const ArmModel& model, const JointVector& q) {
  const ArmFrames f = ForwardKinematics(model, q);
  double lowest = std::min(f.X_WH.translation().z(), f.grasp_W.z());
  for (int i = 1; i < kArmJoints; ++i) lowest = std::min(lowest, f.X_WL[i].translation().z());
  return lowest;
}

bool ElbowClear(const ArmModel& model, const JointVector& q) {
  return ForwardKinematics(model, q).X_WL[3].translation().z() >= kElbowClearance;
}

std::string_view IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kTooNear: return "too_near";
    case IkStatus::kNoSolutionWithinLimits: return "no_solution_within_limits";
  }
  return "unknown";
}

IkResult SolveReach(const ArmModel& model, const ReachTarget& target, const JointVector& seed,
                    const IkOptions& options) {
  const std::optional<IkResult> unspanned = Unspanned(model, target, seed, options);
  if (unspanned) return *unspanned;
  const std::vector<JointVector> seeds{seed, PlanarGuess(model, target, true), PlanarGuess(model, target, false)};
  return Solve(model, [&](const JointVector& q) { return ReachTask(model, target, q); }, seeds, options);
}

std::string DescribeFailure(const IkResult& r) {
  char text[160];
  switch (r.status) {
    case IkStatus::kSolved: return "";
    case IkStatus::kOutOfReach: std::snprintf(text, sizeof text, "out of reach: %.3f m too far", r.position_error); break;
    case IkStatus::kTooNear:
      std::snprintf(text, sizeof text, "too near the shoulder: %.3f m nearer than the elbow folds", r.position_error);
      break;
    case IkStatus::kNoSolutionWithinLimits:
      std::snprintf(text, sizeof text, "no solution within the joint limits (best misses by %.3f m, %.3f rad)",
                    r.position_error, r.angle_error);
      break;
  }
  return text;
}

IkResult SolveLookAt(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& seed,
                     const IkOptions& options) {
  return Solve(model, [&](const JointVector& q) { return GazeTask(model, point_W, q); }, {seed}, options);
}

IkResult SolveView(const ArmModel& model, const Eigen::Vector3d& eye_W, const Eigen::Vector3d& point_W,
                   const JointVector& seed, const IkOptions& options) {
  const Eigen::Vector3d look = (point_W - eye_W).normalized();
  // Planar guesses with the last link level and pointing away from the base, the gaze in the
  // arm's plane: the head's centre behind the camera, the grasp point out along the link.
  Eigen::Vector3d out = eye_W - model.base;
  out = (out - out.dot(look) * look).normalized();
  const Eigen::Vector3d head = eye_W - model.camera.X_HC.translation().x() * look;
  const ReachTarget level{head + model.GraspOffset() * out, out, {}, 0.0};
  const std::vector<JointVector> seeds{seed, PlanarGuess(model, level, true), PlanarGuess(model, level, false)};
  return Solve(model, [&](const JointVector& q) { return ViewTask(model, eye_W, look, q); }, seeds, options);
}

IkResult TrackReach(const ArmModel& model, const ReachTarget& target, const JointVector& seed, int iterations,
                    const IkOptions& options) {
  auto [q, t] = Descend(model, [&](const JointVector& x) { return ReachTask(model, target, x); }, seed,
                        iterations, options);
  return Finish(q, t, Converged(t, options) ? IkStatus::kSolved : IkStatus::kNoSolutionWithinLimits);
}

}  // namespace simrip
