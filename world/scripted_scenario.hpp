// SimRip — deterministic scripted scenarios that feed the mental model directly, standing in
// for sensing until the simulated tabletop exists. Same name and seed, same inputs.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "world/scenario_info.hpp"
#include "world/tick_input.hpp"
#include "world/world_model.hpp"

namespace simrip {

class ScriptedScenario {
 public:
  virtual ~ScriptedScenario() = default;
  //! The input that drives the step into `tick`; call with ticks 1, 2, 3, ... in order.
  virtual TickInput InputFor(Tick tick) = 0;
};

const std::vector<ScenarioInfo>& Scenarios();

//! Null when no scenario has that name.
std::unique_ptr<ScriptedScenario> MakeScenario(std::string_view name, std::uint64_t seed,
                                               const WorldModel& model);

}  // namespace simrip
