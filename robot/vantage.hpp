// SimRip — where the head camera looks at a table point from: high above it with the optical
// axis near vertical, so the point and its neighbours are seen from above, not along the
// table where tokens hide one another.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "robot/inverse_kinematics.hpp"

namespace simrip {

//! m over the table top: a point lower than this (a token) is looked at from a vantage above
//! it; a higher one (a face) by turning the gaze to it.
inline constexpr double kLookFromAboveBelow = 0.15;

struct VantageOptions {
  //! Camera heights above the table top tried, in order, within 0.30–0.55 m: the highest the
  //! arm reaches, as a higher camera sees more. Looking straight down from 0.55 m the 1-rad
  //! camera sees about 0.60 × 0.45 m of the table (from 0.30 m, 0.33 × 0.25 m); a 3 cm token
  //! still spans 32 pixels at 640 × 480.
  std::vector<double> heights{0.55, 0.50, 0.45, 0.40, 0.35, 0.30};
  //! Tilts of the optical axis off vertical tried, in order (radians), the camera leaning back
  //! toward the base, which brings far points within reach. At most 0.7 rad (40°).
  std::vector<double> tilts{0.0, 0.25, 0.5, 0.7};
  //! A turn of the head alone is look enough when it leaves the camera at least the lowest
  //! height above and its axis at most this far off vertical (45°): a survey from high up sees
  //! more of the table than a vantage straight above one point, and nothing hides along rows.
  double turn_off_vertical = 0.785;
  //! ... at most this high (above it a 3 cm token spans under 30 pixels) ...
  double turn_highest = 0.60;
  //! ... with the camera near the arm's upright plane through the point (at most this far
  //! round from it about the base, rad), looking away from the base (the axis's horizontal part
  //! outward at least -sin of `turn_back_most`). A camera off to one side, or beyond the point
  //! looking back, has the arm's own links across the tokens nearer it.
  double turn_round_most = 0.26;
  double turn_back_most = 0.17;
  //! Each vantage is one IK question among many: fewer restarts than a reach.
  IkOptions ik{.restarts = 3, .min_height = 0.03};
};

struct Vantage {
  IkResult ik;              //!< solved, or the best gaze found
  Eigen::Vector3d eye;      //!< the camera position the IK aimed for
  bool from_above = false;  //!< one of the vantages was reached; else the gaze only turned
};

//! The head turned from `seed` to face `point_W`, when that already sees it from above (the
//! camera high enough, its axis steep enough) with the arm Comfortable; else the first vantage
//! over `point_W` (heights within tilts, in the options' order) the arm can take from `seed`
//! comfortably, else the first it can take at all. If none, the look available: the gaze
//! turned through the point from the configuration that came nearest to a vantage, else from
//! `seed`.
Vantage SolveVantage(const ArmModel& model, const Eigen::Vector3d& point_W, const JointVector& seed,
                     const VantageOptions& options = {});

//! The camera position at `height` whose axis, `tilt` off vertical and leaning back toward
//! the base, passes through `point_W`.
Eigen::Vector3d VantageEye(const ArmModel& model, const Eigen::Vector3d& point_W, double height, double tilt);

//! True when no configuration on the straight joint-space line from `from` to `to` (the
//! path MoveJoints follows) has its LowestPoint below min(clearance, the ends' lowest).
bool JointPathClear(const ArmModel& model, const JointVector& from, const JointVector& to, double clearance);

}  // namespace simrip
