// SimRip — the runner for any scene.
#include "plant/scenarios/tabletop_scenarios.hpp"

namespace simrip {

std::unique_ptr<TabletopScenario> MakeSceneScenario(const Scene& scene, std::uint64_t seed) {
  return std::make_unique<TabletopScenario>(scene, seed);
}

}  // namespace simrip
