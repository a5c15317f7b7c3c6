// SimRip — shared layout helpers.
#include "plant/scenarios/layout.hpp"

#include <array>
#include <stdexcept>
#include <utility>

#include "plant/scenarios/user_actions.hpp"
#include "robot/vantage.hpp"

namespace simrip {
namespace {

constexpr double kWatchHeight = 0.64;  //!< m of the camera over the table top, watching
constexpr double kWatchTilt = 0.25;    //!< rad of the camera's axis off vertical, watching

SceneObject Token(std::string name, PlantShape shape, std::string_view colour, double size, double mass, double x,
                  double y) {
  SceneObject object;
  object.name = std::move(name);
  object.shape = shape;
  object.size = Eigen::Vector3d::Constant(size);
  object.colour = TokenColour(colour);
  object.mass = mass;
  object.position = Eigen::Vector2d(x, y);
  return object;
}

}  // namespace

TrueColour TokenColour(std::string_view name) {
  static const std::array<TrueColour, 5> kColours{{{"red", {200, 30, 30}},
                                                    {"green", {30, 170, 50}},
                                                    {"blue", {40, 60, 220}},
                                                    {"yellow", {230, 210, 40}},
                                                    {"purple", {140, 40, 170}}}};
  for (const TrueColour& colour : kColours) {
    if (colour.name == name) return colour;
  }
  throw std::invalid_argument("no token colour named " + std::string(name));
}

SceneObject TokenBall(std::string name, std::string_view colour, double diameter, double mass, double x, double y) {
  return Token(std::move(name), PlantShape::kBall, colour, diameter, mass, x, y);
}

SceneObject TokenBlock(std::string name, std::string_view colour, double edge, double mass, double x, double y) {
  return Token(std::move(name), PlantShape::kBlock, colour, edge, mass, x, y);
}

std::mt19937_64 LayoutRandom(std::uint64_t seed) {
  // A fixed odd constant keeps the layout's stream apart from the noise's.
  return std::mt19937_64(seed ^ 0x9E3779B97F4A7C15ull);
}

double Jitter(std::mt19937_64& random, double amplitude) {
  return std::uniform_real_distribution<double>(-amplitude, amplitude)(random);
}

Eigen::Vector2d DragPointForHandAt(const SceneObject& ball, double hand_x) {
  const Eigen::Vector3d hook = DragHook(UserSpec{}, ball, 0.0);
  return {hand_x - (hook.x() - ball.position.x()), ball.position.y()};
}

JointVector WatchPose(const ArmModel& arm, const Eigen::Vector3d& look_W) {
  // A watch sees the table from high up, leaning back a little toward the base: from
  // kWatchHeight a 1-rad camera takes in about 0.7 × 0.5 m around the point. Where the arm
  // cannot take that view, and for a face, the gaze turns from the arm standing straight up.
  IkResult r;
  if (look_W.z() < kLookFromAboveBelow) {
    r = SolveView(arm, VantageEye(arm, look_W, kWatchHeight, kWatchTilt), look_W, JointVector::Zero());
  }
  if (!r.ok()) r = SolveLookAt(arm, look_W, JointVector::Zero());
  if (!r.ok()) throw std::runtime_error("WatchPose: the arm cannot face the point");
  return r.q;
}

}  // namespace simrip
