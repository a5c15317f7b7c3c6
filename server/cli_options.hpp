// SimRip — what the recording commands share: from command-line values to a recording plan.
#pragma once

#include <cstdint>
#include <expected>
#include <string>

#include "recorder/scenario_recording.hpp"

namespace simrip {

//! A plan for `scenario`; `seconds` <= 0 takes the scenario's default length; `seconds` < 0
//! records until stopped. Fails with a one-line reason for an unknown scenario.
std::expected<RecordingPlan, std::string> PlanFor(const std::string& scenario, std::uint64_t seed, double seconds);

}  // namespace simrip
