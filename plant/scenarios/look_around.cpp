// SimRip — "look_around": objects on both sides of the table; the robot looks to its left,
// to its right and back again with the LookAt procedure, so each side's objects leave the
// camera's view and come back.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {

Scene LookAroundScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  // Each object's y is drawn before its x: the order that fixes the layout a seed gives.
  const double ball_y = 0.4 + Jitter(random, 0.02), ball_x = -0.05 + Jitter(random, 0.02);
  const double green_y = -0.4 + Jitter(random, 0.02), green_x = 0.0 + Jitter(random, 0.02);
  const double yellow_x = 0.15 + Jitter(random, 0.02);
  Scene scene;
  scene.objects.push_back(TokenBall("red ball", "red", 0.06, 0.05, ball_x, ball_y));
  scene.objects.push_back(TokenBlock("green block", "green", 0.05, 0.1, green_x, green_y));
  scene.objects.push_back(TokenBlock("yellow block", "yellow", 0.04, 0.08, yellow_x, 0.0));
  const Eigen::Vector3d left(-0.1, 0.45, 0.0), right(-0.1, -0.45, 0.0);
  for (const Eigen::Vector3d& look : {left, right, left, Eigen::Vector3d(0.0, 0.0, 0.0)}) {
    scene.actions.push_back(RobotWait(1.0));
    scene.actions.push_back(LookAt(look));
  }
  return scene;
}

}  // namespace simrip
