// SimRip — carrying a plan out: each step is POSTed to /v1/commands in turn, and the first
// step the robot refuses or fails ends the plan there, so it never acts on a world that went
// differently than planned.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/api_client.hpp"
#include "clients/language/planner.hpp"

namespace simrip::language {

struct StepResult {
  PlanStep step;
  bool succeeded = false;
  nlohmann::json outcome;  //!< the server's answer, or its error body's fields
  std::string reason;      //!< why it did not succeed
};

//! Runs `steps` until one does not succeed; the results of those run.
std::vector<StepResult> Execute(ApiClient& api, const std::vector<PlanStep>& steps);

//! Whether every step ran and succeeded.
bool AllSucceeded(const std::vector<StepResult>& results, std::size_t planned);

}  // namespace simrip::language
