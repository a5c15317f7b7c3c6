// SimRip — one factory per scenario, each defined in its own file; the registry
// (tabletop_scenarios.hpp) names them.
#pragma once

#include <cstdint>
#include <memory>

#include "plant/scenarios/tabletop_scenario.hpp"

namespace simrip {

std::unique_ptr<TabletopScenario> MakeDragScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeRollOutScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeLookAroundScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeOcclusionScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeWeighScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeCrowdScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeUserMovesScenario(std::uint64_t seed);
std::unique_ptr<TabletopScenario> MakeGlanceAndDragScenario(std::uint64_t seed);

}  // namespace simrip
