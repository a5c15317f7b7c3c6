// SimRip — the registry of scripted tabletop scenarios, by name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "plant/scenarios/tabletop_scenario.hpp"
#include "world/scenario_info.hpp"

namespace simrip {

//! Every scenario, in a fixed order.
const std::vector<ScenarioInfo>& TabletopScenarios();

//! The named scenario at step 0, laid out and scripted from `seed`; null for unknown names.
std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed);

}  // namespace simrip
