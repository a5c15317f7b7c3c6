// SimRip — "occlusion": the robot watches a block; the user's hand comes to hover on the line
// from the camera to the block, covering it, then withdraws. The hover point comes from the
// robot pose the scene starts in, not from the plant's truth.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"
#include "robot/kinematics.hpp"

namespace simrip {

Scene OcclusionScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  const double edge = 0.05;
  // y is drawn before x: the order that fixes the layout a seed gives.
  const double block_y = Jitter(random, 0.02), block_x = 0.05 + Jitter(random, 0.02);
  Scene scene;
  scene.look_at = {0.05, 0.0, 0.0};
  scene.objects.push_back(TokenBlock("yellow block", "yellow", edge, 0.1, block_x, block_y));
  const ArmModel arm = ArmModel::Ripley();
  const Eigen::Vector3d camera = ForwardKinematics(arm, WatchPose(arm, scene.look_at)).X_WC.translation();
  const Eigen::Vector3d block(block_x, block_y, edge / 2.0);
  // A third of the way from the block to the camera: well clear of both.
  const Eigen::Vector3d cover = block + (camera - block) / 3.0;
  scene.actions = {UserWait(0.5), Hover(cover, 1.5)};
  return scene;
}

}  // namespace simrip
