// SimRip — the reach map's report: the grid drawn one row per x, the share of points each act
// reached by area, the failures' reasons counted, and each procedure's episode time.
#pragma once

#include <string>
#include <vector>

#include "soak/reach_map.hpp"

namespace simrip {

//! One point counts as reached when the look, the touch and the grasp all held.
bool Reached(const ReachPoint& point);

//! The text bench/reach_map prints and docs/BENCHMARKS.md keeps. Areas: the robot's half of the
//! table (x < 0) and the middle (x ≥ 0), each whole and by |y| within and beyond 0.25 m.
std::string FormatReachMap(const std::vector<ReachPoint>& points);

}  // namespace simrip
