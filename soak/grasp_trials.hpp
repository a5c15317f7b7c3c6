// SimRip — grasps over the shared workspace, tried in the plant alone: one of the soak's tokens
// (a 3-6 cm ball or cube of 0.02-0.5 kg) anywhere in the workspace, believed 2 mm off, grasped
// from above, lifted, carried at least 15 cm and put down; the truth judges whether it was held
// and whether it stayed in the fingers until they opened.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace simrip {

struct GraspTrial {
  bool ball = false;
  double size = 0.0;  //!< m, the cube's edge or the ball's diameter
  double mass = 0.0;  //!< kg
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  //!< where it lay
  Eigen::Vector2d to = Eigen::Vector2d::Zero();  //!< where it was put
  std::string failed;       //!< the grasp's, lift's or put's reason when one failed
  bool held = false;        //!< the truth: after the lift it was up between the fingers
  bool dropped = false;     //!< the truth: it left the fingers before the put opened them
  double landed_off = 0.0;  //!< m between where it came to rest and where it was put
  //! Grasped, carried and set down within 2 cm of the spot.
  bool right() const { return failed.empty() && held && !dropped && landed_off <= 0.02; }
};

//! One trial on the table `seed` lays out.
GraspTrial RunGraspTrial(std::uint64_t seed);

}  // namespace simrip
