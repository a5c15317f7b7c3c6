// SimRip — the object in the robot's fingers: carried with the self-image's grasp point while
// held, and set down on whatever lies below it when let go.
#pragma once

#include <span>

#include <Eigen/Geometry>
#include <ode/ode.h>

#include "robot/arm_model.hpp"
#include "world/tick_input.hpp"
#include "world/types.hpp"
#include "world/world_model.hpp"

namespace simrip {

//! The grasp point (midway between the fingers) and the head's orientation, in W.
struct GraspFrame {
  Eigen::Vector3d point;
  Eigen::Matrix3d rotation;
};

GraspFrame GraspFrameOf(const ArmModel& arm, const RobotReading& reading);

//! Where a held object whose centre was at `centre_before` with the gripper at `before` is
//! with the gripper at `now`. Its place in the fingers is kept, bounded by the fingers' reach:
//! centred between them along the closing axis, within half a finger across and along them.
Eigen::Vector3d CarriedCentre(const ArmModel& arm, const GraspFrame& before, const GraspFrame& now,
                              const Eigen::Vector3d& centre_before);

//! The height of the centre of an object let go with its centre at `centre`, once it rests on
//! the highest surface straight below its top: one of `others`, the table's top, or the floor
//! beyond the table's edge.
double RestingCentreZ(const WorldModel& model, std::span<const dGeomID> others, const ObjectProperties& properties,
                      const Eigen::Vector3d& centre);

}  // namespace simrip
