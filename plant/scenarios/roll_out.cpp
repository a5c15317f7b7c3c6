// SimRip — "roll_out": the robot looks over the table's right half, where a heavy block
// stands, then turns to watch its left half; the user's hand, hooked behind a ball there,
// flicks it toward the robot's right, out of the camera's view, where it rolls into the
// block, which is out of view too.
#include <numbers>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

constexpr double kDiameter = 0.06;
constexpr double kRobotTurns = 3.0;  //!< seconds the user waits while the robot looks to its right and back

class RollOutScenario : public TabletopScenario {
 public:
  explicit RollOutScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.0, -0.3, 0.0})) {
    const double x = -0.1 + Jitter(0.01), y = 0.2 + Jitter(0.01);
    AddObject(BallOnTable("red ball", TokenColour("red"), kDiameter, 0.05, x, y));
    AddObject(BlockOnTable("blue block", TokenColour("blue"), 0.06, 0.3, -0.1 + Jitter(0.01), -0.45));
    const UserSpec& spec = plant().config().user;
    const double yaw = -std::numbers::pi / 2.0;  // pull along −y
    // The palm stays clear above the ball, so only the fingers push and the ball rolls free
    // when the hand slows.
    const Eigen::Vector3d hook = HandBehindBall(spec, {x, y, kDiameter / 2.0}, kDiameter / 2.0, yaw, 0.003, 0.006);
    QueueRobotPause(1.0);
    QueueRobot([](Skills& skills) { return skills.LookAt({0.0, 0.3, 0.0}); });
    user()
        .Wait(kRobotTurns)
        .MoveHand(hook + Eigen::Vector3d(0.0, 0.0, 0.06), 1.5, yaw)
        .MoveHand(hook, 0.6)
        .Drag({{hook.x(), hook.y() - 0.15}}, 0.35)
        .Lift(0.1, 0.4)
        .MoveHand(spec.hand_rest, 1.2, 0.0);
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeRollOutScenario(std::uint64_t seed) {
  return std::make_unique<RollOutScenario>(seed);
}

}  // namespace simrip
