// SimRip tests — holding the plant's arm still from its truth, for tests that need the arm
// out of the way (or the fingers on an object) without the controller.
#pragma once

#include "plant/plant.hpp"
#include "robot/dynamics.hpp"

namespace simrip::testing {

//! Holds `q` with inertia-scaled PD (20 rad/s, critically damped) plus gravity, from truth.
inline JointVector HoldTorques(const Plant& plant, const JointVector& q) {
  const ArmModel& arm = plant.config().arm;
  const PlantTruth truth(plant);
  const double w = 20.0;
  return GravityTorques(arm, truth.joint_angles()) +
         MassMatrix(arm, truth.joint_angles()) * (w * w * (q - truth.joint_angles()) - 2.0 * w * truth.joint_rates());
}

}  // namespace simrip::testing
