// SimRip — the arm's reach as the plant bears it out: one token at a point of the table,
// looked at, touched and grasped from above over /v1/commands in lock-step, each act judged by
// the truth (its contacts, and the camera the true joints put), each failure with its reason.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace simrip {

//! One act at one point: whether the truth bears it out, and if not, why.
struct ActOutcome {
  bool ok = false;
  std::string why;         //!< empty when ok: the robot's reason, or what the truth saw wrong
  double seconds = 0.0;    //!< the procedure's episode time
};

struct ReachPoint {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  //!< the token's centre on the table, W metres
  //! The look: the camera ends with the token in view, its axis at most kMaxLookOffVertical
  //! off vertical.
  ActOutcome look;
  double look_off_vertical = 0.0;  //!< radians, the camera's axis at the look's end
  ActOutcome touch;  //!< the fingertips on the token and nothing else
  ActOutcome grasp;  //!< the token between the fingers, nothing else struck
};

inline constexpr double kMaxLookOffVertical = 0.785;  //!< 45°
inline constexpr double kReachTokenEdge = 0.045;      //!< the token: a 4.5 cm, 0.1 kg block

//! Records the episode of a token at `at` into `folder` (named for the point) and carries out
//! the look, the touch and the grasp. Throws std::runtime_error when the
//! recording fails.
ReachPoint MapReachAt(const Eigen::Vector2d& at, const std::filesystem::path& folder);

//! The points of a grid `step` apart over x_min ≤ x ≤ x_max, |y| ≤ y_max, x outer, y inner.
std::vector<Eigen::Vector2d> ReachGrid(double x_min, double x_max, double y_max, double step);

}  // namespace simrip
