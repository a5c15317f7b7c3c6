// SimRip — "drag" (the paper's Fig. 5–7): the user's hand comes over a ball, presses lightly on
// it with its fingers hooked behind, pulls it toward the user's edge of the table, lets go.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene DragScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  const double x = -0.05 + Jitter(random, 0.02), y = 0.1 + Jitter(random, 0.02);
  Scene scene;
  scene.look_at = {0.05, 0.0, 0.0};
  scene.objects.push_back(TokenBall("red ball", "red", 0.06, 0.05, x, y));
  // The hand stops at x = 0.3, 0.15 m short of the edge (x = 0.45): the ball stops under the palm.
  scene.actions.push_back(Drag("red ball", DragPointForHandAt(scene.objects.back(), 0.3), 0.15));
  return scene;
}

}  // namespace simrip
