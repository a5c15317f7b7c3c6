// SimRip — "roll_out": the robot looks over the table's right half, where a heavy block
// stands, then turns to watch its left half; the user's hand, hooked behind a ball there,
// flicks it toward the robot's right, out of the camera's view, where it rolls into the
// block, which is out of view too.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene RollOutScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  const double x = -0.1 + Jitter(random, 0.01), y = 0.2 + Jitter(random, 0.01);
  const double block_x = -0.1 + Jitter(random, 0.01);
  Scene scene;
  scene.look_at = {0.0, -0.3, 0.0};
  scene.objects.push_back(TokenBall("red ball", "red", 0.06, 0.05, x, y));
  scene.objects.push_back(TokenBlock("blue block", "blue", 0.06, 0.3, block_x, -0.45));
  scene.actions = {
      // The user waits while the robot looks to its right and back.
      UserWait(3.0),
      Push("red ball", {x, y - 0.15}, 0.35),
      RobotWait(1.0),
      LookAt({0.0, 0.3, 0.0}),
  };
  return scene;
}

}  // namespace simrip
