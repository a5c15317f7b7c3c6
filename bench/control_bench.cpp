// SimRip — cost of Ripley's 5 ms loop: the controller's tick, the plant's step, and both
// together, so "plant + control headless as a multiple of real time" is 5 ms / (step + tick).
#include <benchmark/benchmark.h>

#include "control/arm_controller.hpp"
#include "control/hand_watch.hpp"
#include "control/procedures.hpp"
#include "plant/plant.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {
namespace {

PlantConfig Ready() {
  PlantConfig config;
  config.initial_angles = SolveReach(config.arm, {{-0.15, 0.0, 0.2}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()},
                                     JointVector::Zero()).q;
  return config;
}

//! The controller alone, tracking a Cartesian path (IK every tick), on a fixed sensed state.
void BM_ControllerTick(benchmark::State& state) {
  Plant plant(Ready());
  ArmController controller(plant.config().arm, plant.sensors());
  controller.MoveTo({{-0.1, 0.2, 0.1}, Eigen::Vector3d(0, 0, -1), std::nullopt}, 1e9);
  for (auto _ : state) benchmark::DoNotOptimize(controller.Tick(plant.sensors()));
}
BENCHMARK(BM_ControllerTick);

//! The plant alone: arm, table and a block under the fingers, stepped with fixed torques.
void BM_PlantStep(benchmark::State& state) {
  Plant plant(Ready());
  plant.AddObject({"block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {}, {-0.15, 0.0, 0.025}});
  ArmController controller(plant.config().arm, plant.sensors());
  const ActuatorCommand hold = controller.Tick(plant.sensors());
  for (auto _ : state) plant.Step(hold);
}
BENCHMARK(BM_PlantStep);

//! A whole weighing (grasp, lift, strokes, put back) in the plant: per 5 ms period. With
//! `watching`, the robot watches a user's hand that lies out of its way (at the far edge), so
//! every tick checks the way ahead against it and none waits.
void WeighLoop(benchmark::State& state, bool watching) {
  std::int64_t ticks = 0;
  HandWatch watch;
  watch.See(HandNews{HandZone{{0.45, 0.3}, 0.1}, nullptr});
  for (auto _ : state) {
    Plant plant(Ready());
    plant.AddObject({"block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {}, {-0.15, 0.1, 0.025}});
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    if (watching) skills.WatchForHand(&watch);
    auto weigh = skills.Weigh({-0.15, 0.1, 0.025}, {0.05, 0.05, 0.05});
    while (!weigh->done() && plant.sensors().tick < 6000) plant.Step(weigh->Tick(plant.sensors()));
    ticks += plant.sensors().tick;
  }
  state.SetItemsProcessed(ticks);
  state.counters["real_time_multiple"] = benchmark::Counter(
      static_cast<double>(ticks) * 0.005, benchmark::Counter::kIsRate);
}
void BM_WeighLoop(benchmark::State& state) { WeighLoop(state, false); }
void BM_WeighLoopWatchingTheHand(benchmark::State& state) { WeighLoop(state, true); }
BENCHMARK(BM_WeighLoop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WeighLoopWatchingTheHand)->Unit(benchmark::kMillisecond);

//! Planning a touch (building its procedure, no step run): on an open table, and beside a pile
//! 10.5 cm tall 7.5 cm off, where no turn of the head fits straight down and the touch leans
//! (every head turn and lean tried, each lean's head and fingers sampled every 5 mm).
void TouchPlan(benchmark::State& state, bool beside_a_pile) {
  Plant plant(Ready());
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const Eigen::Vector2d ball(-0.15, 0.1);
  std::vector<Standing> around{{{ball, {0.03, 0.03}}, 0.03}};
  if (beside_a_pile) around.push_back({{ball + Eigen::Vector2d(0.0, 0.075), {0.05, 0.05}}, 0.105});
  skills.KnowSurroundings(around);
  for (auto _ : state) benchmark::DoNotOptimize(skills.Touch({ball.x(), ball.y(), 0.03}));
}
void BM_TouchPlanOnAnOpenTable(benchmark::State& state) { TouchPlan(state, false); }
void BM_TouchPlanBesideAPile(benchmark::State& state) { TouchPlan(state, true); }
BENCHMARK(BM_TouchPlanOnAnOpenTable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TouchPlanBesideAPile)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
