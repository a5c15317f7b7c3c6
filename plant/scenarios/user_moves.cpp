// SimRip — "user_moves": the user gets up from the middle seat and walks to one at the
// robot's right along the far side, the hand going along, while the objects stay put. The
// robot watches the far side, where the user sits, so its camera sees both seats.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene UserMovesScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  // Each object's y is drawn before its x: the order that fixes the layout a seed gives.
  const double ball_y = 0.2 + Jitter(random, 0.02), ball_x = 0.1 + Jitter(random, 0.02);
  const double blue_y = -0.1 + Jitter(random, 0.02), blue_x = -0.1 + Jitter(random, 0.02);
  const double green_y = -0.3 + Jitter(random, 0.02), green_x = 0.2 + Jitter(random, 0.02);
  Scene scene;
  scene.look_at = {0.75, -0.2, 0.3};
  scene.objects.push_back(TokenBall("red ball", "red", 0.06, 0.05, ball_x, ball_y));
  scene.objects.push_back(TokenBlock("blue block", "blue", 0.05, 0.1, blue_x, blue_y));
  scene.objects.push_back(TokenBlock("green block", "green", 0.04, 0.08, green_x, green_y));
  // 1 s in: the user sits a moment first.
  scene.actions.push_back(MoveSeat(-0.4, 3.0, 1.0));
  return scene;
}

}  // namespace simrip
