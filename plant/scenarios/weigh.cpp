// SimRip — "weigh": two blocks alike in size and colour, one twice the other's mass (the seed
// decides which side), both within the band a top-down grasp reaches; the robot weighs each.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene WeighScene(std::uint64_t seed) {
  constexpr double kEdge = 0.05;
  std::mt19937_64 random = LayoutRandom(seed);
  const bool heavy_left = std::bernoulli_distribution(0.5)(random);
  // Each block's y is drawn before its x: the order that fixes the layout a seed gives.
  const double left_y = 0.12 + Jitter(random, 0.01), left_x = -0.15 + Jitter(random, 0.01);
  const double right_y = -0.12 + Jitter(random, 0.01), right_x = -0.15 + Jitter(random, 0.01);
  Scene scene;
  scene.look_at = {-0.1, 0.0, 0.0};
  scene.objects.push_back(TokenBlock("left block", "blue", kEdge, heavy_left ? 0.2 : 0.1, left_x, left_y));
  scene.objects.push_back(TokenBlock("right block", "blue", kEdge, heavy_left ? 0.1 : 0.2, right_x, right_y));
  scene.actions = {RobotWait(0.5), Weigh("left block"), Weigh("right block"), LookAt({0.0, 0.0, 0.0})};
  return scene;
}

}  // namespace simrip
