// SimRip — "weigh": two blocks alike in size and colour, one twice the other's mass (the seed
// decides which side), both within the band a top-down grasp reaches; the robot weighs each.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

constexpr double kEdge = 0.05;

class WeighScenario : public TabletopScenario {
 public:
  explicit WeighScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {-0.1, 0.0, 0.0})) {
    const bool heavy_left = std::bernoulli_distribution(0.5)(layout_random());
    const Eigen::Vector3d left(-0.15 + Jitter(0.01), 0.12 + Jitter(0.01), kEdge / 2.0);
    const Eigen::Vector3d right(-0.15 + Jitter(0.01), -0.12 + Jitter(0.01), kEdge / 2.0);
    const TrueColour blue = TokenColour("blue");
    AddObject(BlockOnTable("left block", blue, kEdge, heavy_left ? 0.2 : 0.1, left.x(), left.y()));
    AddObject(BlockOnTable("right block", blue, kEdge, heavy_left ? 0.1 : 0.2, right.x(), right.y()));
    const Eigen::Vector3d size = Eigen::Vector3d::Constant(kEdge);
    QueueRobotPause(0.5);
    QueueRobot([left, size](Skills& skills) { return skills.Weigh(left, size); });
    QueueRobot([right, size](Skills& skills) { return skills.Weigh(right, size); });
    QueueRobot([](Skills& skills) { return skills.LookAt({0.0, 0.0, 0.0}); });
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeWeighScenario(std::uint64_t seed) { return std::make_unique<WeighScenario>(seed); }

}  // namespace simrip
