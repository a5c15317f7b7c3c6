// SimRip — whether the truth bears out a robot's "cannot reach": a search for the arm's pose
// far wider than the robot's own, at the true object's place.
#pragma once

#include <Eigen/Core>

#include "robot/arm_model.hpp"

namespace simrip {

enum class ReachAct { kTouch, kTopGrasp };

//! Whether `arm` can bring its fingers down onto an object of `size` centred at `centre`
//! from above, as the robot's touch (fingertips on the top) or top grasp (fingers across W's y
//! or x) does: both the act's point and the hover point above it must have a pose within the
//! joint limits, each searched from 64 restarts.
bool ReachableFromAbove(const ArmModel& arm, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, ReachAct act);

}  // namespace simrip
