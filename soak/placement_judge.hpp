// SimRip — whether a put did what its placement says (docs/PLACEMENT.md), judged on the plant's
// truth once the object has settled: true outlines (a block's turned as it lies), where the
// object was before it was picked up, and whose view the sides were taken in.
#pragma once

#include <span>
#include <string>

#include <Eigen/Core>

#include "evaluation/truth_file.hpp"
#include "ports/command_sink.hpp"

namespace simrip {

//! The distance between two tokens' true outlines on the table; 0 when they touch or overlap.
double TrueGap(const TrueObject& a, const TruePose& at_a, const TrueObject& b, const TruePose& at_b);

//! One put with a placement, in the truth's indices.
struct PlacementCase {
  Placement placement = Placement::kNextTo;
  int held = -1;
  int reference = -1;
  int second = -1;  //!< between's other
  Eigen::Vector2d was = Eigen::Vector2d::Zero();     //!< the held token's centre before it was picked up
  Eigen::Vector2d viewer = Eigen::Vector2d::Zero();  //!< whose view the sides are in, W's xy
};

struct PlacementVerdict {
  bool right = false;
  std::string why;     //!< what the relation's rule says went wrong; empty when right
  double error = 0.0;  //!< m, the relation's own measure: off the 2 cm gap beside, off centre on
                       //!< and between, short of 15 cm further away, off the mirror image
};

//! The rule, on the settled poses: on, centred within 1 cm and resting on the other's top;
//! beside (next to, left of, ...), the outlines 1-3 cm apart, on the side named (within 35°;
//! next to takes the side toward where the object was only when that side has room);
//! between, the midpoint within 1 cm; away from, 15 cm further than before; the other side,
//! across the viewer's line of sight; all but on, resting on the table.
PlacementVerdict JudgePlacement(const PlacementCase& put, std::span<const TrueObject> objects,
                                std::span<const TruePose> settled);

}  // namespace simrip
