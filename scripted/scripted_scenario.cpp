#include "scripted/scripted_scenario.hpp"

#include <cmath>

#include "scripted/scenario_parts.hpp"

namespace simrip {
namespace {

// The world numbers objects 1, 2, 3... in the order they appear; the scripts rely on that.

//! Shared by all scripts: time from ticks, the arm's gesture every tick, the user at 10 Hz.
class ScriptBase : public ScriptedScenario {
 public:
  ScriptBase(std::uint64_t seed, const WorldModel& model) : random_(seed), model_(model) {}

 protected:
  TickInput Sensed(Tick tick, double phase, double user_y) {
    const double t = static_cast<double>(tick) * model_.dt_seconds();
    TickInput input;
    input.robot = ArmGesture(t, phase);
    if (IsFrameTick(tick, model_)) input.user_head = UserHead(t, user_y);
    return input;
  }
  Tick TicksIn(double seconds) const {
    return static_cast<Tick>(std::llround(seconds / model_.dt_seconds()));
  }

  ScenarioRandom random_;
  const WorldModel model_;
};

//! 20 objects, one pushed every half second, the arm moving, the user present and changing
//! seat now and then; objects leave the view and return, and are briefly occluded.
class Reference : public ScriptBase {
 public:
  using ScriptBase::ScriptBase;

  TickInput InputFor(Tick tick) override {
    const Tick minute = TicksIn(60.0);
    const double seat = (tick / minute) % 2 == 0 ? 0.0 : 0.25;
    TickInput input = Sensed(tick, 0.0, seat);
    if (tick == 1) LayOut(input);
    if (tick % TicksIn(0.5) == 0) Push(input);
    const Tick cycle = tick % TicksIn(10.0);
    const ObjectId wanderer = static_cast<ObjectId>(1 + (tick / TicksIn(10.0)) % kObjects);
    if (cycle == TicksIn(2.0)) input.observations.push_back(Unseen(wanderer, ObjectStatus::kOutOfView));
    if (cycle == TicksIn(5.0)) input.observations.push_back(SeenMoving(wanderer, {0.0, 0.0, 0.0}));
    if (cycle == TicksIn(7.0)) input.observations.push_back(Unseen(wanderer, ObjectStatus::kOccluded));
    if (cycle == TicksIn(7.5)) input.observations.push_back(SeenMoving(wanderer, {0.0, 0.0, 0.0}));
    return input;
  }

 private:
  static constexpr int kObjects = 20;

  void LayOut(TickInput& input) {
    for (int i = 0; i < kObjects; ++i) {
      const double x = -0.30 + 0.15 * (i % 5) + random_.Uniform(-0.02, 0.02);
      const double y = -0.45 + 0.30 * (i / 5) + random_.Uniform(-0.03, 0.03);
      const Color color = PaletteColor(i);
      if (i % 3 == 2) {
        input.observations.push_back(AppearBlock(color, 0.05, 0.2 + 0.1 * (i % 2), x, y));
      } else {
        const double radius = (i % 2 == 0) ? 0.025 : 0.035;
        input.observations.push_back(AppearBall(color, radius, 0.05 + 0.05 * (i % 4), x, y));
      }
    }
  }

  //! Pushes alternate direction per object, so objects wander about their places.
  void Push(TickInput& input) {
    const auto index = static_cast<std::size_t>(random_.Below(kObjects));
    const double angle = random_.Uniform(0.0, 2.0 * M_PI) + (pushes_[index]++ % 2 == 1 ? M_PI : 0.0);
    const double speed = random_.Uniform(0.15, 0.35);
    input.observations.push_back(SeenMoving(static_cast<ObjectId>(index + 1),
                                            {speed * std::cos(angle), speed * std::sin(angle), 0.0}));
  }

  std::array<int, kObjects> pushes_{};
};

//! Six balls thrown onto the table: they roll, collide and come to rest.
class Bounce : public ScriptBase {
 public:
  using ScriptBase::ScriptBase;

  TickInput InputFor(Tick tick) override {
    TickInput input = Sensed(tick, 1.0, 0.0);
    input.robot->joints = ArmGesture(0.0, 1.0).joints;  // the arm holds still here
    if (tick != 1) return input;
    for (int i = 0; i < 6; ++i) {
      // On a ring about the table's centre, thrown roughly at the centre so they meet.
      const double at = M_PI * i / 3.0 + random_.Uniform(-0.2, 0.2);
      Observation ball = AppearBall(PaletteColor(i), 0.03, 0.1, 0.3 * std::cos(at), 0.3 * std::sin(at));
      const double angle = at + M_PI + random_.Uniform(-0.3, 0.3);
      const double speed = random_.Uniform(0.3, 0.6);
      ball.velocity = Vec3{speed * std::cos(angle), speed * std::sin(angle), 0.0};
      input.observations.push_back(ball);
    }
    return input;
  }
};

//! A ball rolls out of view and keeps being simulated, then rolls back into view; a block is
//! briefly occluded; the arm keeps moving.
class LeaveReturn : public ScriptBase {
 public:
  using ScriptBase::ScriptBase;

  TickInput InputFor(Tick tick) override {
    TickInput input = Sensed(tick, 2.0, 0.0);
    if (tick == 1) {
      speed_ = random_.Uniform(0.35, 0.45);
      input.observations.push_back(AppearBall(PaletteColor(2), 0.03, 0.1, 0.0, -0.3));
      input.observations.push_back(AppearBall(PaletteColor(0), 0.03, 0.1, 0.2, 0.2));
      input.observations.push_back(AppearBlock(PaletteColor(1), 0.05, 0.3, -0.1, 0.1));
    }
    if (tick == TicksIn(0.5)) input.observations.push_back(SeenMoving(1, {0.0, speed_, 0.0}));
    if (tick == TicksIn(1.5)) input.observations.push_back(Unseen(1, ObjectStatus::kOutOfView));
    if (tick == TicksIn(3.0)) input.observations.push_back(Unseen(3, ObjectStatus::kOccluded));
    if (tick == TicksIn(3.6)) input.observations.push_back(SeenMoving(3, {0.0, 0.0, 0.0}));
    if (tick == TicksIn(6.0)) input.observations.push_back(SeenMoving(1, {0.0, -speed_, 0.0}));
    return input;
  }

 private:
  double speed_ = 0.0;
};

}  // namespace

std::unique_ptr<ScriptedScenario> MakeReferenceScript(std::uint64_t seed, const WorldModel& model) {
  return std::make_unique<Reference>(seed, model);
}

std::unique_ptr<ScriptedScenario> MakeBounceScript(std::uint64_t seed, const WorldModel& model) {
  return std::make_unique<Bounce>(seed, model);
}

std::unique_ptr<ScriptedScenario> MakeLeaveReturnScript(std::uint64_t seed, const WorldModel& model) {
  return std::make_unique<LeaveReturn>(seed, model);
}

}  // namespace simrip
