// SimRip — the placement trials summed up by relation (bench/placements): how many came out
// right, were refused, failed or broke the rule, the rule's error median and p95, and the put's
// episode time; then each wrong trial's reason.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "soak/placement_trials.hpp"

namespace simrip {

//! One relation's trials, by table seed.
struct RelationTrials {
  Placement placement = Placement::kNextTo;
  std::vector<std::pair<std::uint64_t, PlacementTrial>> trials;
};

//! A markdown table, one row per relation, and the wrong trials below it.
std::string FormatPlacementReport(const std::vector<RelationTrials>& relations);

}  // namespace simrip
