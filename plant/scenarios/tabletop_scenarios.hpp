// SimRip — the registry of built-in tabletop scenarios, by name, each a Scene laid out from a
// seed, and the runner for any scene.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plant/scenarios/scene.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "world/scenario_info.hpp"

namespace simrip {

//! Every built-in scenario, in a fixed order.
const std::vector<ScenarioInfo>& TabletopScenarios();

//! The scene the named built-in lays out for `seed`, named, described and timed as the
//! registry lists it; nothing for unknown names.
std::optional<Scene> BuiltInScene(std::string_view name, std::uint64_t seed);

//! `scene` at step 0; `seed` drives only the sensor noise. Throws as TabletopScenario does.
std::unique_ptr<TabletopScenario> MakeSceneScenario(const Scene& scene, std::uint64_t seed);

//! The named built-in at step 0, laid out and scripted from `seed`; null for unknown names.
std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed);

}  // namespace simrip
