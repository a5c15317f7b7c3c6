// SimRip — room for the head over a crowded table. With the gripper pointing straight down,
// the head box hangs a finger's length above the fingertips: head_size.y along the closing
// axis, head_size.x across it. Coming down beside a pile, the fingers may find room where the
// head, 14 cm wide, meets the pile's top; turning the head about the vertical clears it.
#pragma once

#include <functional>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "control/grip_room.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! An object believed to stand near where the robot acts: its outline and its top's height.
struct Standing {
  Footprint footprint;
  double top = 0.0;  //!< m above the table
};

//! m under the head's bottom within which a top still counts as in its way: the belief's errors.
inline constexpr double kHeadSlack = 0.004;

//! The head's outline seen from above, the grasp point at `grasp_xy`, the fingers closing along
//! `closing` (W's xy, unit), against those of `around` whose tops rise within kHeadSlack of
//! `head_bottom` (m above the table): the least gap between the outlines, negative where they
//! overlap; +infinity when no top rises that high. The gap is measured along the axis that
//! separates them best, so it never exceeds the true distance.
double HeadGap(const ArmModel& model, const Eigen::Vector2d& grasp_xy, const Eigen::Vector2d& closing,
               double head_bottom, std::span<const Standing> around);

//! The closing axis (W's xy, unit) among turns of 15° about the vertical that gives the head
//! the most room (HeadGap) and that `usable` accepts; nullopt when none is usable.
std::optional<Eigen::Vector2d> RoomiestHeadTurn(const ArmModel& model, const Eigen::Vector2d& grasp_xy,
                                                double head_bottom, std::span<const Standing> around,
                                                const std::function<bool(const Eigen::Vector2d&)>& usable);

//! The gripper pointing along `approach` (unit), its fingers closed along `closing` (unit, at
//! right angles to it), the fingertips at `tips`.
struct HandPose {
  Eigen::Vector3d tips, approach, closing;
};

//! The least room, m, between the head and the closed fingers of `hand` and the objects of
//! `around` (each an upright box from the table to its top), over points every 5 mm on the
//! faces of the two boxes; negative, the deepest a point lies in one, where they meet.
double HandRoom(const ArmModel& model, const HandPose& hand, std::span<const Standing> around);

//! The height of the head's bottom when the grasp point is at `grasp_z`, pointing straight down.
inline double HeadBottom(const ArmModel& model, double grasp_z) { return grasp_z + model.gripper.finger_size.z() / 2.0; }

}  // namespace simrip
