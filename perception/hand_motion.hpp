// SimRip — how far the user's hand moved between two frames, on the table plane. The image of
// a hand partly out of the frame is cut by the border, which drags its centroid along with
// the cut; then a side of its box the border did not touch in either frame still moves with
// the hand, and that side's midpoint stands in for the centroid.
#pragma once

#include <optional>

#include "perception/percepts.hpp"

namespace simrip {

//! A sighting of the hand with the camera that made it.
struct HandSighting {
  HandPercept hand;
  render::Camera camera;
};

//! The hand's shift from `before` to `now` in the table plane (z = 0); none when the border
//! cut every side of the box in one frame or the other.
std::optional<Eigen::Vector3d> HandShift(const HandSighting& before, const HandSighting& now);

}  // namespace simrip
