// SimRip — the scenario registry and determinism: same seed, same sensor stream, bit for bit.
#include "tabletop/scenario_registry.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "tests/plant/sensor_bytes.hpp"

namespace simrip {
namespace {

//! The raw bytes of every Proprioception for `steps` steps.
std::vector<unsigned char> SensorBytes(std::string_view name, std::uint64_t seed, int steps) {
  auto scenario = MakeTabletopScenario(name, seed);
  std::vector<unsigned char> bytes;
  for (int i = 0; i < steps; ++i) {
    scenario->Step();
    testing::AppendSensorBytes(*scenario, bytes);
  }
  return bytes;
}

TEST(TabletopScenariosTest, RegistryNamesEveryScenarioAndNothingElse) {
  std::set<std::string> names;
  for (const ScenarioInfo& info : TabletopScenarios()) {
    names.insert(info.name);
    EXPECT_FALSE(info.description.empty());
    EXPECT_GT(info.default_seconds, 0.0);
    auto scenario = MakeTabletopScenario(info.name, 1);
    ASSERT_NE(scenario, nullptr) << info.name;
    EXPECT_EQ(scenario->step_count(), 0);
    scenario->Step();
    EXPECT_EQ(scenario->step_count(), 1);
    EXPECT_EQ(scenario->sensors().tick, 1);
  }
  EXPECT_EQ(names, (std::set<std::string>{"drag", "roll_out", "look_around", "occlusion", "weigh", "crowd",
                                          "user_moves", "glance_and_drag", "grounding"}));
  EXPECT_EQ(MakeTabletopScenario("no_such_scenario", 1), nullptr);
  EXPECT_EQ(MakeTabletopScenario("", 1), nullptr);
}

TEST(TabletopScenariosTest, SameSeedSameSensorStreamOtherSeedAnother) {
  // 400 steps (2 s) reach the hand's first contacts and the robot's first moves.
  for (const ScenarioInfo& info : TabletopScenarios()) {
    const auto a = SensorBytes(info.name, 11, 400);
    const auto b = SensorBytes(info.name, 11, 400);
    const auto c = SensorBytes(info.name, 12, 400);
    EXPECT_EQ(a, b) << info.name;
    EXPECT_NE(a, c) << info.name;
  }
}

TEST(TabletopScenariosTest, SameSeedSameTruthAtTheEnd) {
  // The whole drag, hand contact and all, replays exactly.
  auto run = [] {
    auto s = MakeTabletopScenario("drag", 5);
    s->RunUntil(6.0);
    const ObjectTruth ball = PlantTruth(s->plant()).object(0);
    return std::pair(ball.position, PlantTruth(s->plant()).user_hand().translation());
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace simrip
