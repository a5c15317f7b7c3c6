// SimRip — numerical inverse kinematics: damped least squares from the current
// configuration, then from a few fixed restarts, clamped to the joint limits.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "robot/arm_model.hpp"

namespace simrip {

//! Where the grasp point should be, and optionally how the gripper is turned.
struct ReachTarget {
  Eigen::Vector3d position;                     //!< the grasp point, in W
  std::optional<Eigen::Vector3d> approach;      //!< unit; the gripper points along it (e.g. -z: from above)
  std::optional<Eigen::Vector3d> closing_axis;  //!< unit, ⟂ approach; the fingers close along ±it
  double tool_offset = 0.0;  //!< metres along the approach past the grasp point (0.03: fingertips)
};

enum class IkStatus {
  kSolved,
  kOutOfReach,              //!< farther from the shoulder than the straight arm reaches
  //! nearer the shoulder than the arm folds: with the approach given, the wrist (joint 5)
  //! would have to come closer to the shoulder than the elbow's limit lets it
  kTooNear,
  kNoSolutionWithinLimits,  //!< within reach, but no configuration inside the limits fits
};
std::string_view IkStatusName(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNoSolutionWithinLimits;
  JointVector q = JointVector::Zero();  //!< the solution, or the best configuration found
  //! metres, at q; for kOutOfReach how much too far, for kTooNear how much too near
  double position_error = 0.0;
  double angle_error = 0.0;             //!< radians between wanted and reached axes, at q
  bool ok() const { return status == IkStatus::kSolved; }
};

struct IkOptions {
  int max_iterations = 200;    //!< per start
  int restarts = 8;            //!< extra starts after the seed
  double damping = 0.02;       //!< λ of damped least squares, in metres
  double position_tolerance = 2e-4;
  double angle_tolerance = 2e-3;
  //! The best configuration found counts as solved this close to the target (m, rad): at the
  //! edge of the joint limits the descent stalls tenths of a millimetre short, finer than the
  //! controller tracks or the camera sees.
  double accept_position = 1e-3;
  double accept_angle = 0.01;
  double angle_weight = 0.2;   //!< metres per radian: trades orientation against position error
  double min_height = 0.005;   //!< every joint and the grasp point stay this far above the table top
  //! rad per iteration at most that each roll joint is drawn toward zero, and an elbow bent
  //! down toward straight, within the task's null space: seven joints leave a freedom the task
  //! does not fix, and without a preference the arm wanders along it, move after move, into
  //! contorted poses at its limits.
  double posture_step = 0.01;
};

//! The grasp point onto `target`: from `seed`, from the two planar guesses (elbow up and down)
//! through the target, and from restarts. A target the arm cannot span is refused before any
//! search: kOutOfReach or kTooNear, with how far it misses.
IkResult SolveReach(const ArmModel& model, const ReachTarget& target, const JointVector& seed,
                    const IkOptions& options = {});

//! Why a failed solve failed, in words: "out of reach: 0.120 m too far", "too near the
//! shoulder: 0.050 m nearer than the elbow folds", "no solution within the joint limits
//! (best misses by 0.004 m, 0.020 rad)".
std::string DescribeFailure(const IkResult& result);

//! Turns the head so its gaze (+x, the camera's optical axis) passes through `point_W`.
IkResult SolveLookAt(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& seed,
                     const IkOptions& options = {});

//! Moves the head so the camera's origin is at `eye_W` and its optical axis passes through
//! `point_W` (the roll about the axis is free): position and gaze solved together.
IkResult SolveView(const ArmModel& model, const Eigen::Vector3d& eye_W, const Eigen::Vector3d& point_W,
                   const JointVector& seed, const IkOptions& options = {});

//! The height above the table top of the lowest of the joints past the base, the head's
//! centre and the grasp point: what IkOptions::min_height bounds.
double LowestPoint(const ArmModel& model, const JointVector& q);

//! m above the table top the elbow keeps in a comfortable pose: over a pile of two of the
//! tallest tokens (6 cm each), so the upper arm and forearm pass above every token.
inline constexpr double kElbowClearance = 0.13;

//! An arm with its elbow bent up and every joint off its limits: what a solve returns when it
//! can. From an elbow bent down (a look's vantage left it so) the solution nearest the seed
//! kept it bent down, and the reaches after it ended pinned at a limit, short of their point.
//! The base faces the table too: a look near the post from the upright arm had turned the base
//! 2.7 rad round and leant the arm back over it. And the elbow stays above the tokens: a
//! hover solved from a look's pose, the wrist at its limit, had laid the elbow on a block.
bool Comfortable(const ArmModel& model, const JointVector& q);

//! Whether the elbow (joint 3) is at least kElbowClearance above the table top.
bool ElbowClear(const ArmModel& model, const JointVector& q);

//! A few damped least-squares iterations from `seed`, no restarts: cheap enough for every
//! control tick, where the previous target is an excellent start.
IkResult TrackReach(const ArmModel& model, const ReachTarget& target, const JointVector& seed, int iterations,
                    const IkOptions& options = {});

}  // namespace simrip
