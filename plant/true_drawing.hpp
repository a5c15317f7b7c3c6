// SimRip — the ground-truth tabletop as the renderer's drawing: what a camera really sees.
#pragma once

#include "plant/plant.hpp"
#include "render/drawing.hpp"
#include "robot/kinematics.hpp"

namespace simrip {

//! The table, the floor, every object in its true colour, Ripley's links, head and fingers,
//! and the user's head and hand, all where they really are.
render::Drawing TrueDrawing(const Plant& plant);

//! Ripley's links (posed by `frames`), head (at X_WH) and fingers `gripper_opening` apart.
void AddArmPrimitives(const ArmModel& arm, const ArmFrames& frames, const Eigen::Isometry3d& X_WH,
                      double gripper_opening, render::Drawing& drawing);

}  // namespace simrip
