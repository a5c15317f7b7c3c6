// SimRip — the robot's self-image in the mental model: Ripley's arm model with the geometry
// this world model stores, so the self-image and the real arm share one kinematics (robot/).
#pragma once

#include "robot/arm_model.hpp"
#include "world/world_model.hpp"

namespace simrip {

ArmModel SelfImageArm(const WorldModel& model);

//! The sensed angles, as float from the sensor, in the kinematics' vector type.
JointVector SensedAngles(const RobotReading& reading);

}  // namespace simrip
