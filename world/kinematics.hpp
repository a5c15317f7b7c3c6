// SimRip — forward kinematics of Ripley's 7-joint arm, which carries the head at its end.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "world/tick_input.hpp"
#include "world/world_model.hpp"

namespace simrip {

struct LinkPose {
  Eigen::Vector3d center;         //!< middle of the link's cylinder, in W
  Eigen::Quaterniond orientation;  //!< the cylinder's axis is its local +z
};

struct ArmPose {
  std::array<LinkPose, kJointCount> links;
  LinkPose head;  //!< the head box, whose local +x is the camera's gaze
};

//! Joint axes alternate z (yaw/roll) and y (pitch), starting with the base's yaw.
ArmPose ForwardKinematics(const WorldModel& model, const std::array<float, kJointCount>& joints);

}  // namespace simrip
