// SimRip — Ripley's 5 ms motion loop: the target point moves along a smooth path, IK turns it
// into joint targets, and an inertia-scaled PD law plus the model's gravity torques drives
// the joints. In training mode only gravity is compensated, so a person can pose the arm.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <utility>

#include "robot/arm_model.hpp"
#include "robot/body_io.hpp"
#include "robot/dynamics.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {

struct ControllerGains {
  //! rad/s: closed-loop bandwidth of every joint (the PD gains are M(q)·ω², M(q)·2ζω). 20 rad/s
  //! keeps ω·dt = 0.1, well inside what a 5 ms explicit loop holds stably.
  double bandwidth = 20.0;
  double damping_ratio = 1.0;
  //! kg·m² added to each joint's own inertia in the PD gains, as an actuator's rotor would: the
  //! head's roll alone has about 0.001, too little stiffness to hold a 0.5 kg ball held a few
  //! millimetres off its axis (the gaze sagged 0.036 rad). Negligible at the heavy joints.
  double actuator_inertia = 0.002;
  //! Weight of the newest finite difference in the velocity estimate (exponential filter):
  //! angle noise differentiated at 200 Hz would otherwise dominate the damping term.
  double velocity_filter = 0.3;
  //! Weight of each tick's reading in the learnt payload (exponential filter): a time
  //! constant of about 0.25 s, long against the torque sensors' noise.
  double payload_filter = 0.02;
  double training_damping = 4.0;  //!< rad/s: M(q)·this·q̇ in training mode, so a pushed arm comes to rest
  int ik_iterations = 4;          //!< per tick, warm-started from the previous joint target
};

enum class ControlMode { kHold, kCartesian, kJoint, kTraining };

class ArmController {
 public:
  //! Starts holding the pose `first` reports: a controller always knows where the arm is.
  ArmController(const ArmModel& model, const Proprioception& first, const ControllerGains& gains = {});

  //! One 5 ms tick: the torques (clipped to the limits) and gripper force for this period.
  ActuatorCommand Tick(const Proprioception& sensed);

  //! Moves the grasp point (or tool point) along a minimum-jerk path from the current target.
  //! Fails, leaving the motion unchanged, when the end cannot be reached. Where following that
  //! path tick by tick would turn the base to face away from the table (|q0| > π/2) though
  //! neither end does (the solve escaping a joint's limit by swinging the arm round and over
  //! backwards), the joints move straight to the end instead.
  IkResult MoveTo(const ReachTarget& goal, double duration);
  //! Follows any path of targets over [0, duration], e.g. a replayed gesture.
  void Follow(std::function<ReachTarget(double)> path, double duration);
  //! Moves the joints with minimum jerk to `goal` (used where the task is not a point: gaze).
  void MoveJoints(const JointVector& goal, double duration);
  //! Holds the current joint target (and is no longer paused).
  void Hold();
  //! Gravity compensation only: the arm holds any pose and yields when pushed.
  void StartTraining();
  //! While paused the motion's clock stands still, so the arm stops where its path has come
  //! to and goes on from there once resumed, the rest of the path unchanged.
  void Pause(bool paused) { paused_ = paused; }
  //! The way the grasp point has still to go: from where the sensed angles put it now to where
  //! the motion ends (here, when holding), in W.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> WayAhead() const;

  //! N per finger: + squeezes, − holds the fingers open.
  void SetGripperForce(double force) { gripper_force_ = force; }
  //! Opens (or closes in) the fingers to `gap` m between their inner faces, at most `force` N
  //! per finger, and holds them there.
  void OpenGripperTo(double gap, double force) {
    gripper_force_ = -std::abs(force);
    gripper_open_to_ = gap;
  }
  //! While on, the controller learns the mass of a load held `beyond_grasp` past the grasp
  //! point from its joint torques, still or moving, and carries it in gravity
  //! compensation and the PD's inertia: a load it did not know would sag the wrist by tenths of
  //! a radian. Off forgets it.
  void LearnPayload(bool on, double beyond_grasp = 0.0);
  const Payload& payload() const { return payload_; }

  bool motion_done() const { return elapsed_ >= duration_; }
  ControlMode mode() const { return mode_; }
  const JointVector& joint_target() const { return q_target_; }
  const JointVector& estimated_angles() const { return q_; }
  const JointVector& estimated_rates() const { return v_; }
  //! The current reach target (the path's sample this tick), if moving in Cartesian space.
  const std::optional<ReachTarget>& reach_target() const { return reach_; }
  const ArmModel& model() const { return model_; }

 private:
  void AdvanceTarget();
  void UpdatePayload(const Proprioception& sensed);

  ArmModel model_;
  ControllerGains gains_;
  JointVector q_ = JointVector::Zero();
  JointVector v_ = JointVector::Zero();
  JointVector q_target_ = JointVector::Zero();
  JointVector v_target_ = JointVector::Zero();
  JointVector a_target_ = JointVector::Zero();
  ControlMode mode_ = ControlMode::kHold;
  //! Whether following `path` from the joint target, tick by tick, turns the base to face away
  //! from the table where neither the joint target nor `end` does, or ends more than
  //! kTrackedEndTolerance from the path's goal: tracking that winds a joint to its limit on the
  //! way stops short of a goal the solve from the start reaches (a soak's hover from a vantage,
  //! the wrist's rolls wound to 2.8 rad, ended 2.8 cm off). Either way the move goes in joint
  //! space to `end`, the solve's.
  bool TrackingFails(const std::function<ReachTarget(double)>& path, double duration, const JointVector& end) const;

  std::function<ReachTarget(double)> path_;
  std::function<JointVector(double)> joint_path_;
  std::optional<ReachTarget> reach_;
  double elapsed_ = 0.0;
  double duration_ = 0.0;
  double gripper_force_ = -3.0;
  double gripper_open_to_ = std::numeric_limits<double>::infinity();
  bool learning_payload_ = false;
  bool paused_ = false;
  Payload payload_;
};

}  // namespace simrip
