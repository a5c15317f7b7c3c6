// SimRip — "look_around": objects on both sides of the table; the robot looks to its left,
// to its right and back again with the LookAt procedure, so each side's objects leave the
// camera's view and come back.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

class LookAroundScenario : public TabletopScenario {
 public:
  explicit LookAroundScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.0, 0.0, 0.0})) {
    AddObject(BallOnTable("red ball", TokenColour("red"), 0.06, 0.05, -0.05 + Jitter(0.02), 0.4 + Jitter(0.02)));
    AddObject(BlockOnTable("green block", TokenColour("green"), 0.05, 0.1, 0.0 + Jitter(0.02), -0.4 + Jitter(0.02)));
    AddObject(BlockOnTable("yellow block", TokenColour("yellow"), 0.04, 0.08, 0.15 + Jitter(0.02), 0.0));
    const Eigen::Vector3d left(-0.1, 0.45, 0.0), right(-0.1, -0.45, 0.0);
    QueueRobotPause(1.0);
    QueueRobot([left](Skills& skills) { return skills.LookAt(left); });
    QueueRobotPause(1.0);
    QueueRobot([right](Skills& skills) { return skills.LookAt(right); });
    QueueRobotPause(1.0);
    QueueRobot([left](Skills& skills) { return skills.LookAt(left); });
    QueueRobotPause(1.0);
    QueueRobot([](Skills& skills) { return skills.LookAt({0.0, 0.0, 0.0}); });
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeLookAroundScenario(std::uint64_t seed) {
  return std::make_unique<LookAroundScenario>(seed);
}

}  // namespace simrip
