// SimRip — the registry of scripted tabletop scenarios, by name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "plant/scenarios/tabletop_scenario.hpp"

namespace simrip {

struct TabletopScenarioInfo {
  std::string name;          //!< e.g. "drag"
  std::string description;   //!< one sentence for people choosing one
  double default_seconds = 0.0;  //!< long enough for the script to play out and settle
};

//! Every scenario, in a fixed order.
const std::vector<TabletopScenarioInfo>& TabletopScenarios();

//! The named scenario at step 0, laid out and scripted from `seed`; null for unknown names.
std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed);

}  // namespace simrip
