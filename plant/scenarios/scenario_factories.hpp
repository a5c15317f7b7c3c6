// SimRip — the built-in scenarios' scenes, one builder per scenario, each in its own file,
// laying the table out from the seed; the registry (tabletop/scenario_registry.hpp) names them and
// gives each its name, description and length.
#pragma once

#include <cstdint>

#include "plant/scenarios/scene.hpp"

namespace simrip {

Scene DragScene(std::uint64_t seed);
Scene RollOutScene(std::uint64_t seed);
Scene LookAroundScene(std::uint64_t seed);
Scene OcclusionScene(std::uint64_t seed);
Scene WeighScene(std::uint64_t seed);
Scene CrowdScene(std::uint64_t seed);
Scene UserMovesScene(std::uint64_t seed);
Scene GlanceAndDragScene(std::uint64_t seed);
Scene GroundingScene(std::uint64_t seed);

}  // namespace simrip
