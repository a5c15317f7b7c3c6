// SimRip — "occlusion": the robot watches a block; the user's hand comes to hover on the line
// from the camera to the block, covering it, then withdraws. The hover point comes from the
// robot pose the script commanded, not from the plant's truth.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

const Eigen::Vector3d kLook(0.05, 0.0, 0.0);

class OcclusionScenario : public TabletopScenario {
 public:
  explicit OcclusionScenario(std::uint64_t seed) : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), kLook)) {
    const double edge = 0.05;
    const Eigen::Vector3d block(0.05 + Jitter(0.02), Jitter(0.02), edge / 2.0);
    AddObject(BlockOnTable("yellow block", TokenColour("yellow"), edge, 0.1, block.x(), block.y()));
    const Eigen::Vector3d camera = ForwardKinematics(arm(), WatchPose(arm(), kLook)).X_WC.translation();
    // A third of the way from the block to the camera: well clear of both.
    const Eigen::Vector3d cover = block + (camera - block) / 3.0;
    const UserSpec& spec = plant().config().user;
    user().Wait(0.5).MoveHand(cover, 1.5).Wait(1.5).MoveHand(spec.hand_rest, 1.5);
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeOcclusionScenario(std::uint64_t seed) {
  return std::make_unique<OcclusionScenario>(seed);
}

}  // namespace simrip
