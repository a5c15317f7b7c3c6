// SimRip — the grasp trials summed up by shape and size (bench/grasps): how many were grasped,
// carried without a drop and set down where they were put; then each wrong trial and why.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "soak/grasp_trials.hpp"

namespace simrip {

//! A markdown table, a row per shape and 1 cm size band and one for all, the wrong trials below.
std::string FormatGraspReport(const std::vector<std::pair<std::uint64_t, GraspTrial>>& trials);

}  // namespace simrip
