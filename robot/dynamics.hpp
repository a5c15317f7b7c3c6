// SimRip — the arm's rigid-body model: gravity torques and the joint-space mass matrix.
// Bodies: seven solid cylinders, and the head box with both fingers (their joint centre of
// mass stays on the head's axis whatever the opening, so it is fixed to the head).
#pragma once

#include <Eigen/Core>

#include "robot/arm_model.hpp"

namespace simrip {

//! Joint torques that hold configuration q still against gravity, optionally with a point
//! load of `payload_kg` at the grasp point.
JointVector GravityTorques(const ArmModel& model, const JointVector& q, double payload_kg = 0.0);

//! M(q): kinetic energy = ½ q̇ᵀ M q̇. Used to scale PD gains to the inertia each joint moves.
Eigen::Matrix<double, kArmJoints, kArmJoints> MassMatrix(const ArmModel& model, const JointVector& q,
                                                         double payload_kg = 0.0);

//! Per-joint torque caused by a unit point load (1 kg) at the grasp point: τ_load ≈ m · this.
JointVector UnitLoadTorques(const ArmModel& model, const JointVector& q);

}  // namespace simrip
