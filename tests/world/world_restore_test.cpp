#include <thread>

#include <gtest/gtest.h>

#include "tests/world/run_scenario.hpp"

namespace simrip {
namespace {

// Restores the state at `from` into `world`, replays the logged inputs and checks every
// later state equals the original byte for byte.
void ExpectReplayMatches(World& world, const testing::Run& run, Tick from) {
  world.Restore(DecodeState(run.states[from]).value());
  std::vector<Event> events;
  for (Tick tick = from + 1; tick < static_cast<Tick>(run.states.size()); ++tick) {
    world.Step(run.inputs[tick - 1], events);
    ASSERT_EQ(EncodeState(world.Save()), run.states[tick]) << "diverged at tick " << tick;
  }
}

TEST(WorldRestoreTest, RestoreIntoAFreshWorldReplaysBitForBit) {
  const auto run = testing::RunScenario("bounce", 7, 600);
  for (Tick from : {0, 1, 37, 250}) {
    World fresh{WorldModel{}};
    ExpectReplayMatches(fresh, run, from);
  }
}

TEST(WorldRestoreTest, RestoreIntoAUsedWorldReplaysBitForBit) {
  const auto run = testing::RunScenario("reference", 2, 500);
  World used{WorldModel{}};
  ExpectReplayMatches(used, run, 300);  // same bodies: state is written over them
  ExpectReplayMatches(used, run, 100);
  World other{WorldModel{}};
  const auto bounce = testing::RunScenario("bounce", 1, 50);
  ExpectReplayMatches(other, bounce, 10);
  ExpectReplayMatches(other, run, 200);  // other bodies: they are rebuilt
}

TEST(WorldRestoreTest, RestoreAcrossRemovalsReplaysBitForBit) {
  testing::Run run;
  World world{WorldModel{}};
  auto script = MakeScriptedScenario("bounce", 3, WorldModel{});
  run.states.push_back(EncodeState(world.Save()));
  for (Tick tick = 1; tick <= 300; ++tick) {
    TickInput input = script->InputFor(tick);
    if (tick == 80 || tick == 81) {
      Observation remove;
      remove.kind = ObservationKind::kRemove;
      remove.object = tick == 80 ? 2 : 5;
      input.observations.push_back(remove);
    }
    run.inputs.push_back(input);
    world.Step(input, run.events);
    run.states.push_back(EncodeState(world.Save()));
  }
  World fresh{WorldModel{}};
  ExpectReplayMatches(fresh, run, 120);
}

TEST(WorldRestoreTest, TwoWorldsStepInTwoThreadsWithoutDisturbingEachOther) {
  const auto bounce = testing::RunScenario("bounce", 9, 400);
  const auto reference = testing::RunScenario("reference", 9, 400);
  testing::Run bounce_again, reference_again;
  std::thread a([&] { bounce_again = testing::RunScenario("bounce", 9, 400); });
  std::thread b([&] { reference_again = testing::RunScenario("reference", 9, 400); });
  a.join();
  b.join();
  EXPECT_EQ(bounce_again.states, bounce.states);
  EXPECT_EQ(reference_again.states, reference.states);
}

}  // namespace
}  // namespace simrip
