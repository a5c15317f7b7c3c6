// SimRip — a viewer's frame V in the table frame W, from the mental model at one time.
//
// V (docs/ARCHITECTURE.md, section 5): origin at the viewer's eye, +x forward = the gaze projected onto the table
// plane, +y the viewer's left, +z up (W's +z). V is level by construction, so "left of" is a
// sign test on p_V.y and heights never tilt it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "query/query_service.hpp"

namespace simrip {

//! Who looks.
enum class ViewerKind {
  kUser,    //!< the tracked user head, facing the table centre
  kRobot,   //!< the robot's head camera
  kTop,     //!< above the table centre, forward +x of W
  kEye,     //!< any eye point looking at a look point
  kObject,  //!< an object as the viewer, looking at a look point
};

//! A viewer as a request names it.
struct ViewerSpec {
  ViewerKind kind = ViewerKind::kTop;
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero();   //!< kEye only
  Eigen::Vector3d look_W = Eigen::Vector3d::Zero();  //!< kEye and kObject
  ObjectId object = 0;                               //!< kObject only
};

//! Height of the top viewer's eye above the table centre, metres: only its origin's height,
//! which no relation uses (distances are in the table plane).
inline constexpr double kTopViewerHeight = 1.0;

//! A horizontal direction shorter than this (of a unit gaze) counts as no direction: the gaze
//! is within about 6° of vertical, where its projection is mostly noise.
inline constexpr double kMinHorizontalGaze = 0.1;

//! "user", "robot", "top" as ViewerKind; nullopt for anything else (eye and object viewers are
//! named by their parameters, not by a word).
std::optional<ViewerKind> ParseViewerName(std::string_view name);

//! The name an answer reports: "user", "robot", "top", "eye" or the object's id ("o3").
std::string ViewerName(const ViewerSpec& viewer);

//! X_WV: the level frame at origin_W whose +x is forward_W projected onto the table plane.
//! nullopt when forward_W has (almost) no horizontal part.
std::optional<Eigen::Isometry3d> LevelFrame(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& forward_W);

//! The object `id` as the model has it at world.t; unknown_object if it is not in the model
//! or is gone (a gone object has no position the model stands by).
QueryResult<const ObjectView*> PresentObject(const WorldView& world, ObjectId id);

//! X_WV of `viewer` in `world`. The user's head is tracked by position only, so the user is
//! taken to face the table centre (W's origin); the robot looks along its camera's optical
//! axis (the head frame's +x, robot/arm_model.hpp), from the head's centre. Errors: no user
//! head or no robot reading yet (not_yet_seen), an object viewer not in the model (unknown_object)
//! or gone, a look point on the eye (bad_request).
QueryResult<Eigen::Isometry3d> ViewerFrameAt(const WorldView& world, const ViewerSpec& viewer);

}  // namespace simrip
