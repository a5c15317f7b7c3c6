// SimRip — "glance_and_drag": the robot watches the user first, so the model tracks their
// head, then looks at a table of five tokens; 2.5 s in the user drags the red ball 0.35 m
// toward their edge past the others. The scene for questions from the user's point of view
// ("what is on my left") and the demo's default. The other tokens lie clear of the hand's
// path: a block in it would be pushed along unseen under the palm.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/user_script.hpp"

namespace simrip {
namespace {

constexpr double kBall = 0.06;  //!< diameter, m
const Eigen::Vector2d kDragged(-0.05, 0.1);

class GlanceAndDragScenario : public TabletopScenario {
 public:
  explicit GlanceAndDragScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.75, 0.0, 0.3})) {
    AddObject(BallOnTable("red ball", TokenColour("red"), kBall, 0.05, kDragged.x(), kDragged.y()));
    AddObject(BlockOnTable("blue block", TokenColour("blue"), 0.05, 0.1, 0.1, -0.15));
    AddObject(BallOnTable("green ball", TokenColour("green"), kBall, 0.05, -0.15, -0.05));
    AddObject(BlockOnTable("yellow block", TokenColour("yellow"), 0.04, 0.08, 0.2, -0.03));
    AddObject(BallOnTable("purple ball", TokenColour("purple"), kBall, 0.05, 0.05, -0.2));
    QueueRobotPause(0.5);
    QueueRobot([](Skills& skills) { return skills.LookAt({0.05, 0.0, 0.0}); });
    const UserSpec& spec = plant().config().user;
    const Eigen::Vector3d centre(kDragged.x(), kDragged.y(), kBall / 2.0);
    const Eigen::Vector3d hook = HandBehindBall(spec, centre, kBall / 2.0, 0.0);
    user()
        .Wait(2.5)
        .MoveHand(hook + Eigen::Vector3d(0.0, 0.0, 0.05), 1.5)
        .Press(1.0, 1.2)
        .Drag({{0.3, kDragged.y()}}, 0.15)
        .Lift(0.1, 0.5)
        .MoveHand(spec.hand_rest, 1.5);
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeGlanceAndDragScenario(std::uint64_t seed) {
  return std::make_unique<GlanceAndDragScenario>(seed);
}

}  // namespace simrip
