#include "server/cli_options.hpp"

#include <cmath>

namespace simrip {

std::expected<RecordingPlan, std::string> PlanFor(const std::string& scenario, std::uint64_t seed, double seconds) {
  const ScenarioInfo* info = nullptr;
  std::string names;
  for (const ScenarioInfo& candidate : Scenarios()) {
    if (candidate.name == scenario) info = &candidate;
    names += (names.empty() ? "" : ", ") + candidate.name;
  }
  if (info == nullptr) return std::unexpected("unknown scenario '" + scenario + "'; choose one of: " + names);
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.seed = seed;
  const double length = seconds == 0.0 ? info->default_seconds : seconds;
  plan.ticks = length < 0.0 ? 0 : static_cast<Tick>(std::llround(length / plan.model.dt_seconds()));
  return plan;
}

}  // namespace simrip
