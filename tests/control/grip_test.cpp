// SimRip — the grip holds: over random tokens, masses, belief errors and start ticks, a
// weighing's object stays put in the fingers from the squeeze to the put-down, judged on the
// plant's truth in the hand's frame.
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "control/procedures.hpp"
#include "tests/control/plant_loop.hpp"

namespace simrip {
namespace {

using testing::ReadyConfig;

struct GripCase {
  PlantObjectSpec token;
  Eigen::Vector3d believed;  //!< where the robot thinks the token's centre is
  int idle_ticks = 0;        //!< the arm held still this long first: the weighing lands on another tick
  std::uint64_t plant_seed = 1;
};

GripCase RandomCase(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(random); };
  GripCase c;
  const double side = between(0.03, 0.06);
  const bool ball = unit(random) < 0.5;
  const Eigen::Vector3d centre(between(-0.25, -0.05), between(-0.2, 0.2), side / 2.0);
  c.token = {ball ? "red ball" : "red block", ball ? PlantShape::kBall : PlantShape::kBlock,
             Eigen::Vector3d::Constant(side), between(0.05, 0.3), {"red", {220, 40, 40}}, centre};
  c.believed = centre + Eigen::Vector3d(between(-0.008, 0.008), between(-0.008, 0.008), 0.0);
  c.idle_ticks = static_cast<int>(between(0, 60));
  c.plant_seed = random();
  return c;
}

struct GripRun {
  ProcedureOutcome outcome;
  double worst_slip = 0.0;  //!< m the token moved in the hand's frame while held
};

//! Weighs `c`'s token, recording how far it moves in the fingers from the squeeze's end to the
//! put's opening.
GripRun WeighAndWatch(const GripCase& c) {
  Plant plant(ReadyConfig(c.plant_seed));
  const PlantObjectIndex token = plant.AddObject(c.token);
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  for (int i = 0; i < c.idle_ticks; ++i) plant.Step(controller.Tick(plant.sensors()));
  auto weigh = skills.Weigh(c.believed, c.token.size);
  const PlantTruth truth(plant);
  const auto in_hand = [&] { return truth.head_pose().inverse() * truth.object(token).position; };
  GripRun run;
  std::optional<Eigen::Vector3d> held_at;
  bool holding = false;
  for (int tick = 0; tick < 8000 && !weigh->done(); ++tick) {
    plant.Step(weigh->Tick(plant.sensors()));
    const std::string phase = weigh->phase();
    if (phase == "lift" && !held_at) held_at = in_hand();  // the squeeze has closed on it
    holding = held_at && (holding || phase == "lift") && phase != "open";
    if (holding) run.worst_slip = std::max(run.worst_slip, (in_hand() - *held_at).norm());
  }
  run.outcome = weigh->outcome().value_or(ProcedureOutcome{ProcedureStatus::kFailed, "timed out", 0.0, 0.0});
  return run;
}

TEST(GripTest, AWeighedTokenMovesAtMostFiveMillimetresInTheFingers) {
  std::mt19937_64 random(16);
  for (int i = 0; i < 10; ++i) {
    const GripCase c = RandomCase(random);
    const GripRun run = WeighAndWatch(c);
    std::printf("%s %.3f m %.3f kg at (%.3f, %.3f), idle %d: slip %.4f m, read %.4f kg, %s\n", c.token.name.c_str(),
                c.token.size.x(), c.token.mass, c.token.position.x(), c.token.position.y(), c.idle_ticks,
                run.worst_slip, run.outcome.value, run.outcome.reason.c_str());
    ASSERT_TRUE(run.outcome.ok()) << c.token.name << " case " << i << ": " << run.outcome.reason;
    EXPECT_LE(run.worst_slip, 0.005) << c.token.name << " case " << i;
    EXPECT_NEAR(run.outcome.value, c.token.mass, 0.03) << c.token.name << " case " << i;
  }
}

}  // namespace
}  // namespace simrip
