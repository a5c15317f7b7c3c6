// SimRip — the arm's rigid-body model: gravity torques and the joint-space mass matrix.
// Bodies: seven solid cylinders, and the head box with both fingers (their joint centre of
// mass stays on the head's axis whatever the opening, so it is fixed to the head).
#pragma once

#include <Eigen/Core>

#include "robot/arm_model.hpp"

namespace simrip {

//! A point load the gripper holds: its mass, and how far past the grasp point along the
//! approach axis its centre hangs (a small object is held above its centre).
struct Payload {
  double kg = 0.0;
  double beyond_grasp = 0.0;  //!< m
};

//! Joint torques that hold configuration q still against gravity, with the load if any.
JointVector GravityTorques(const ArmModel& model, const JointVector& q, const Payload& payload = {});

//! M(q): kinetic energy = ½ q̇ᵀ M q̇, the load's included. Scales the PD gains to the inertia
//! each joint moves.
Eigen::Matrix<double, kArmJoints, kArmJoints> MassMatrix(const ArmModel& model, const JointVector& q,
                                                         const Payload& payload = {});

//! Per-joint torque caused by a unit point load (1 kg) `beyond_grasp` past the grasp point
//! along the approach axis: τ_load ≈ m · this.
JointVector UnitLoadTorques(const ArmModel& model, const JointVector& q, double beyond_grasp = 0.0);

}  // namespace simrip
