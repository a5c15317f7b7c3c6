// SimRip — placements tried in the plant alone: a seeded table of 3-6 cm balls and blocks, the
// held token grasped, lifted and set down at the spot PlacementSpot finds from beliefs 2 mm
// off (as the model's are), then judged on the settled truth (JudgePlacement). No camera, no
// model: the geometry and the arm, fast enough for hundreds of trials.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ports/command_sink.hpp"
#include "soak/placement_judge.hpp"

namespace simrip {

struct PlacementTrial {
  std::string refused;  //!< PlacementSpot's reason when it found no spot
  std::string failed;   //!< the grasp's, lift's or put's reason when one failed
  PlacementVerdict verdict;
  std::vector<std::string> strikes;  //!< the robot's contacts with anything but the held token
  double put_seconds = 0.0;          //!< episode seconds the put took
  //! Right: set down, the rule kept, nothing else struck.
  bool right() const { return refused.empty() && failed.empty() && verdict.right && strikes.empty(); }
};

//! One trial of `placement` on the table `seed` lays out: the reference 12-16 cm from the held
//! token (between: a second one with 2.5-4 cm of room each side), a bystander 14 cm or more
//! from all of them, the sides taken in the user's or the robot's view.
PlacementTrial RunPlacementTrial(Placement placement, std::uint64_t seed);

}  // namespace simrip
