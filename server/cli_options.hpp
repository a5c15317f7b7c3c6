// SimRip — what the recording commands share: from command-line values to a recording plan.
#pragma once

#include <cstdint>
#include <expected>
#include <optional>
#include <string>

#include "recorder/scenario_catalog.hpp"
#include "recorder/scenario_recording.hpp"

namespace simrip {

//! The longest episode a command will plan: about 115 days.
inline constexpr double kMaxEpisodeSeconds = 1e7;

//! A plan for `scenario` lasting `seconds`; without seconds, the scenario's own length, or
//! until stopped when `forever_by_default`. Fails with a one-line reason for an unknown scenario
//! or a length that is not a finite number of whole ticks up to kMaxEpisodeSeconds.
std::expected<RecordingPlan, std::string> PlanFor(const std::string& scenario, std::uint64_t seed,
                                                  std::optional<double> seconds, bool forever_by_default);

//! "http://ADDR:PORT", with an IPv6 address in brackets.
std::string ServerUrl(const std::string& address, std::uint16_t port);

}  // namespace simrip
