// SimRip — re-running a recorded tabletop episode from what its file keeps: the scenario or
// scene, the seed, the model, the length and the robot's command log. The plant, the model and
// the log are deterministic, so the replay's episode is the original's, tick for tick.
#pragma once

#include <expected>
#include <filesystem>
#include <string>

#include "tabletop/scenario_recording.hpp"

namespace simrip {

//! The plan that records `episode` again: headless, through its latest committed tick, with its
//! command log replayed. Fails, saying why, for a file that is not an episode, an episode of no
//! known scenario or scene, or a damaged log.
std::expected<RecordingPlan, std::string> ReplayPlanFor(const std::filesystem::path& episode);

}  // namespace simrip
