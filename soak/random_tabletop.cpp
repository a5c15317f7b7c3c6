#include "soak/random_tabletop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scene_actions.hpp"
#include "plant/scenarios/scene_format.hpp"
#include "robot/arm_model.hpp"

namespace simrip {
namespace {

constexpr std::array<const char*, 5> kColours = {"red", "green", "blue", "yellow", "purple"};
//! m above the table of the palm's centre when the user holds a hand over a token: the
//! fingers, hanging 5 cm below it, clear the tallest token (6 cm) by 3 cm all the way there
//! from the hand's rest, so the hand comes and goes without striking any.
constexpr double kHoverHeight = 0.14;

//! The radius of the circle a token's footprint fits in.
double FootprintRadius(const SceneObject& object) { return object.size.head<2>().norm() / 2.0; }

bool Apart(const Scene& scene, const SceneObject& candidate, double gap) {
  for (const SceneObject& other : scene.objects) {
    const double room = FootprintRadius(other) + FootprintRadius(candidate) + gap;
    if ((other.position - candidate.position).norm() < room) return false;
  }
  return true;
}

//! The user pushes the token with the largest |y| straight off that side of the table, `when`
//! (0..1) of the way through the spread's push window.
SceneAction PushOffTheSide(const Scene& scene, const TabletopSpread& spread, double when) {
  const auto outermost = std::ranges::max_element(scene.objects, {}, [](const SceneObject& o) { return std::abs(o.position.y()); });
  const double side = outermost->position.y() < 0.0 ? -1.0 : 1.0;
  const double past_the_edge = scene_format::kTableHalfY + scene_format::kPushOffReach / 2.0;
  SceneAction push = Push(outermost->name, {outermost->position.x(), side * past_the_edge}, scene_format::kDefaultPushSpeed,
                          spread.push_from + (spread.push_until - spread.push_from) * when);
  push.amid_commands = true;
  return push;
}

}  // namespace

TabletopSpread WorkspaceSpread() {
  constexpr double kInside = 0.02;
  TabletopSpread spread;
  spread.x_min = kWorkspaceXMin + kInside;
  spread.x_max = kWorkspaceXMax - kInside;
  spread.y_max = kWorkspaceHalfY - kInside;
  return spread;
}

Scene RandomTabletop(std::uint64_t seed, const TabletopSpread& spread) {
  std::mt19937_64 random = LayoutRandom(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "soak-" + std::to_string(seed);
  scene.description = "a random tabletop of the soak";
  scene.seconds = 1.0;
  scene.look_at = {(spread.x_min + spread.x_max) / 2.0, 0.0, 0.0};
  const int wanted = spread.min_tokens + static_cast<int>(random() % (spread.max_tokens - spread.min_tokens + 1));
  // Rejection sampling: a token that finds no room in its tries is left out, so a crowded
  // draw gives fewer tokens rather than overlapping ones.
  for (int token = 0, tries = 0; token < wanted && tries < 2000; ++tries) {
    const std::string colour = kColours[random() % kColours.size()];
    const bool ball = random() % 2 == 0;
    const double size = 0.03 + 0.03 * unit(random);
    const double mass = 0.02 + 0.48 * unit(random);
    const double x = spread.x_min + (spread.x_max - spread.x_min) * unit(random);
    const double y = spread.y_max * (2.0 * unit(random) - 1.0);
    const std::string name = colour + (ball ? " ball " : " block ") + std::to_string(token + 1);
    SceneObject object = ball ? TokenBall(name, colour, size, mass, x, y) : TokenBlock(name, colour, size, mass, x, y);
    if (!Apart(scene, object, spread.gap)) continue;
    scene.objects.push_back(std::move(object));
    ++token;
  }
  if (seed % 2 == 1 && !scene.objects.empty()) scene.actions.push_back(PushOffTheSide(scene, spread, unit(random)));
  // Drawn after the tokens and the push, so those stay what they were before hovers.
  std::vector<double> hover_times;
  for (int i = 0; i < spread.hovers && !scene.objects.empty(); ++i) {
    hover_times.push_back(spread.push_from + (spread.push_until - spread.push_from) * unit(random));
  }
  std::ranges::sort(hover_times);  // one actor's actions in time order
  for (const double at : hover_times) {
    const SceneObject& below = scene.objects[random() % scene.objects.size()];
    const Eigen::Vector3d over(below.position.x(), below.position.y(), kHoverHeight);
    SceneAction hover = Hover(over, spread.hover_seconds, at);
    hover.amid_commands = true;
    scene.actions.push_back(hover);
  }
  // One actor's actions in time order; a scene's actions lie within its length.
  std::ranges::stable_sort(scene.actions, {}, &SceneAction::at);
  for (const SceneAction& action : scene.actions) scene.seconds = std::max(scene.seconds, action.at + 10.0);
  return scene;
}

}  // namespace simrip
