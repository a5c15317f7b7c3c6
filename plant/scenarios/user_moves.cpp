// SimRip — "user_moves": the user gets up from the middle seat and walks to one at the
// robot's right along the far side, the hand going along, while the objects stay put. The
// robot watches the far side, where the user sits, so its camera sees both seats.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

constexpr double kNewSeat = -0.4;

class UserMovesScenario : public TabletopScenario {
 public:
  explicit UserMovesScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.75, -0.2, 0.3})) {
    AddObject(BallOnTable("red ball", TokenColour("red"), 0.06, 0.05, 0.1 + Jitter(0.02), 0.2 + Jitter(0.02)));
    AddObject(BlockOnTable("blue block", TokenColour("blue"), 0.05, 0.1, -0.1 + Jitter(0.02), -0.1 + Jitter(0.02)));
    AddObject(BlockOnTable("green block", TokenColour("green"), 0.04, 0.08, 0.2 + Jitter(0.02), -0.3 + Jitter(0.02)));
  }

 private:
  void OnStep() override {
    if (step_count() != kStartStep) return;
    const UserSpec& spec = plant().config().user;
    user().MoveSeat(kNewSeat, 3.0);
    user().MoveHand(spec.hand_rest + Eigen::Vector3d(0.0, kNewSeat - spec.seat_y, 0.0), 3.0);
  }
  static constexpr std::int64_t kStartStep = 200;  //!< 1 s in: the user sits a moment first
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeUserMovesScenario(std::uint64_t seed) {
  return std::make_unique<UserMovesScenario>(seed);
}

}  // namespace simrip
