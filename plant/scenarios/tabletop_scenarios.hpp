// SimRip — the runner for any scene: a built-in's (plant/scenarios/scenario_factories.hpp) or
// a scene file's. Which built-ins exist, and under which names, is the scenario registry's
// (tabletop/scenario_registry.hpp).
#pragma once

#include <cstdint>
#include <memory>

#include "plant/scenarios/scene.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"

namespace simrip {

//! `scene` at step 0; `seed` drives only the sensor noise. Throws as TabletopScenario does.
std::unique_ptr<TabletopScenario> MakeSceneScenario(const Scene& scene, std::uint64_t seed);

}  // namespace simrip
