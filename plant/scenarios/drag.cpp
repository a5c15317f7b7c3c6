// SimRip — "drag" (the paper's Fig. 5–7): the user's hand comes over a ball, presses lightly on
// it with its fingers hooked behind, pulls it toward the user's edge of the table, lets go.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

constexpr double kDiameter = 0.06;

class DragScenario : public TabletopScenario {
 public:
  explicit DragScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.05, 0.0, 0.0})) {
    const double x = -0.05 + Jitter(0.02), y = 0.1 + Jitter(0.02);
    AddObject(BallOnTable("red ball", TokenColour("red"), kDiameter, 0.05, x, y));
    const UserSpec& spec = plant().config().user;
    const Eigen::Vector3d hook = HandBehindBall(spec, {x, y, kDiameter / 2.0}, kDiameter / 2.0, 0.0);
    // The drag ends 0.15 m short of the edge (x = 0.45): the ball stops under the palm.
    user()
        .MoveHand(hook + Eigen::Vector3d(0.0, 0.0, 0.05), 1.5)
        .Press(1.0, 1.2)
        .Drag({{0.3, y}}, 0.15)
        .Lift(0.1, 0.5)
        .MoveHand(spec.hand_rest, 1.5);
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeDragScenario(std::uint64_t seed) { return std::make_unique<DragScenario>(seed); }

}  // namespace simrip
