// SimRip — the 5 ms loop: estimate, advance the target, IK, PD + gravity, clip.
#include "control/arm_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/min_jerk.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

//! m: a Cartesian move whose dry run ends farther than this from its goal goes in joint space;
//! the procedures' moves settle within 5 mm (SkillOptions::settle_tolerance).
constexpr double kTrackedEndTolerance = 0.005;

}  // namespace

ArmController::ArmController(const ArmModel& model, const Proprioception& first, const ControllerGains& gains)
    : model_(model), gains_(gains), q_(first.joint_angles), q_target_(first.joint_angles) {}

ActuatorCommand ArmController::Tick(const Proprioception& sensed) {
  const double dt = kControlPeriodSeconds;
  const JointVector rate = (sensed.joint_angles - q_) / dt;
  v_ = gains_.velocity_filter * rate + (1.0 - gains_.velocity_filter) * v_;
  q_ = sensed.joint_angles;
  if (learning_payload_) UpdatePayload(sensed);

  ActuatorCommand command;
  command.gripper_force = gripper_force_;
  command.gripper_open_to = gripper_open_to_;
  const auto M = MassMatrix(model_, q_, payload_);
  const JointVector gravity = GravityTorques(model_, q_, payload_);
  if (mode_ == ControlMode::kTraining) {
    command.torque = gravity - gains_.training_damping * (M * v_);
    q_target_ = q_;
  } else {
    AdvanceTarget();
    const double w = gains_.bandwidth;
    auto stiff = M;
    stiff.diagonal().array() += gains_.actuator_inertia;
    command.torque = gravity + stiff * (w * w * (q_target_ - q_) + 2.0 * gains_.damping_ratio * w * (v_target_ - v_));
  }
  for (int i = 0; i < kArmJoints; ++i) {
    const double limit = model_.joints[i].max_torque;
    command.torque[i] = std::clamp(command.torque[i], -limit, limit);
  }
  return command;
}

void ArmController::LearnPayload(bool on, double beyond_grasp) {
  learning_payload_ = on;
  payload_ = {on ? payload_.kg : 0.0, beyond_grasp};
}

void ArmController::UpdatePayload(const Proprioception& sensed) {
  if (mode_ == ControlMode::kTraining) return;
  // What the arm's own gravity and the inertia of its planned motion leave over, projected on
  // a unit load's torques, is the load's mass (as weighing reads it); a load still resting on
  // the table reads as none. Learnt while moving too: a load unknown at a move's start would
  // sag the wrist all the way.
  const JointVector unit = UnitLoadTorques(model_, q_, payload_.beyond_grasp);
  const JointVector inertia = MassMatrix(model_, q_, payload_) * a_target_;
  const JointVector left = sensed.joint_torques - GravityTorques(model_, q_) - inertia;
  const double kg = std::max(0.0, unit.dot(left) / unit.squaredNorm());
  payload_.kg += gains_.payload_filter * (kg - payload_.kg);
}

void ArmController::AdvanceTarget() {
  const double dt = kControlPeriodSeconds;
  const JointVector before = q_target_;
  if (!paused_) elapsed_ = std::min(elapsed_ + dt, duration_);
  if (mode_ == ControlMode::kCartesian) {
    reach_ = path_(elapsed_);
    q_target_ = TrackReach(model_, *reach_, q_target_, gains_.ik_iterations).q;
  } else if (mode_ == ControlMode::kJoint) {
    q_target_ = joint_path_(elapsed_);
  }
  const JointVector v_before = v_target_;
  v_target_ = (q_target_ - before) / dt;
  a_target_ = (v_target_ - v_before) / dt;
}

IkResult ArmController::MoveTo(const ReachTarget& goal, double duration) {
  const IkResult check = SolveReach(model_, goal, q_target_);
  if (!check.ok()) return check;
  const ArmFrames f = ForwardKinematics(model_, q_target_);
  ReachTarget start = goal;
  start.position = f.grasp_W + goal.tool_offset * f.approach();
  if (goal.approach) start.approach = f.approach();
  if (goal.closing_axis) start.closing_axis = f.closing_axis();
  const CartesianPath path(start, goal, duration);
  const auto target = [path](double t) { return path.At(t); };
  if (TrackingFails(target, duration, check.q)) {
    MoveJoints(check.q, duration);
  } else {
    Follow(target, duration);
  }
  return check;
}

bool ArmController::TrackingFails(const std::function<ReachTarget(double)>& path, double duration,
                                  const JointVector& end) const {
  const auto away = [](const JointVector& q) { return std::abs(q[0]) > std::numbers::pi / 2.0; };
  const bool may_turn_away = !away(q_target_) && !away(end);
  // The same ticks AdvanceTarget will take, so a path that passes is followed exactly.
  JointVector q = q_target_;
  for (double t = 0.0; t < duration;) {
    t = std::min(t + kControlPeriodSeconds, duration);
    q = TrackReach(model_, path(t), q, gains_.ik_iterations).q;
    if (may_turn_away && away(q)) return true;
  }
  const ReachTarget goal = path(duration);
  const ArmFrames f = ForwardKinematics(model_, q);
  return (f.grasp_W + goal.tool_offset * f.approach() - goal.position).norm() > kTrackedEndTolerance;
}

void ArmController::Follow(std::function<ReachTarget(double)> path, double duration) {
  mode_ = ControlMode::kCartesian;
  path_ = std::move(path);
  elapsed_ = 0.0;
  duration_ = duration;
}

void ArmController::MoveJoints(const JointVector& goal, double duration) {
  mode_ = ControlMode::kJoint;
  reach_.reset();
  const JointVector from = q_target_;
  joint_path_ = [from, goal, duration](double t) -> JointVector { return from + MinJerk(t, duration) * (goal - from); };
  elapsed_ = 0.0;
  duration_ = duration;
}

void ArmController::Hold() {
  mode_ = ControlMode::kHold;
  paused_ = false;
  reach_.reset();
  elapsed_ = duration_ = 0.0;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ArmController::WayAhead() const {
  const Eigen::Vector3d now = ForwardKinematics(model_, q_).grasp_W;
  if (mode_ == ControlMode::kCartesian) {
    const ReachTarget end = path_(duration_);  // its position is the tool point, tool_offset past the grasp
    return {now, end.position - end.tool_offset * end.approach.value_or(Eigen::Vector3d::Zero())};
  }
  if (mode_ == ControlMode::kJoint) return {now, ForwardKinematics(model_, joint_path_(duration_)).grasp_W};
  return {now, now};
}

void ArmController::StartTraining() {
  mode_ = ControlMode::kTraining;
  reach_.reset();
  elapsed_ = duration_ = 0.0;
}

}  // namespace simrip
