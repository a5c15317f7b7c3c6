#include "tabletop/scenario_registry.hpp"

#include <set>

#include <gtest/gtest.h>

namespace simrip {
namespace {

std::vector<TickInput> Inputs(const std::string& name, std::uint64_t seed, Tick ticks) {
  auto script = MakeScriptedScenario(name, seed, WorldModel{});
  std::vector<TickInput> inputs;
  for (Tick tick = 1; tick <= ticks; ++tick) inputs.push_back(script->InputFor(tick));
  return inputs;
}

TEST(ScriptedScenarioTest, ListsTheBuiltInScenarios) {
  std::set<std::string> names;
  for (const ScenarioInfo& info : ScriptedScenarios()) {
    names.insert(info.name);
    EXPECT_FALSE(info.description.empty());
    EXPECT_NE(MakeScriptedScenario(info.name, 1, WorldModel{}), nullptr);
  }
  EXPECT_EQ(names, (std::set<std::string>{"reference", "bounce", "leave_return"}));
  EXPECT_EQ(MakeScriptedScenario("nope", 1, WorldModel{}), nullptr);
}

TEST(ScriptedScenarioTest, SameSeedSameInputs) {
  EXPECT_EQ(Inputs("reference", 4, 300), Inputs("reference", 4, 300));
  EXPECT_NE(Inputs("reference", 4, 300), Inputs("reference", 5, 300));
}

TEST(ScriptedScenarioTest, ReferenceLaysOutTwentyObjectsAndKeepsPushing) {
  const auto inputs = Inputs("reference", 1, 1000);
  EXPECT_EQ(inputs[0].observations.size(), 20u);
  int pushes = 0, frames = 0;
  for (const TickInput& input : inputs) {
    ASSERT_TRUE(input.robot.has_value());  // proprioception every tick
    frames += input.user_head.has_value();
    for (const Observation& o : input.observations) pushes += o.kind == ObservationKind::kUpdate;
  }
  EXPECT_EQ(frames, 100);  // the user's head comes with camera frames, at 10 Hz
  EXPECT_GE(pushes, 20);
}

}  // namespace
}  // namespace simrip
