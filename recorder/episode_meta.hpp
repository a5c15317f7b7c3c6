// SimRip — the metadata every new episode starts with, whatever records it: a scenario, a
// tabletop or a real robot's frames.
#pragma once

#include <cstdint>
#include <string>

#include "recorder/recorder.hpp"
#include "schema/episode_store.hpp"
#include "world/world_model.hpp"

namespace simrip {

//! An episode of `scenario` and `seed`: id "SCENARIO-sSEED-STAMP-SUFFIX" (a random suffix keeps
//! two recordings in one second apart), the software's version, the wall clock's start time in
//! UTC, and the model and periods it is recorded with. No scene: a tabletop's recorder adds it.
EpisodeMeta NewEpisodeMeta(const std::string& scenario, std::uint64_t seed, const WorldModel& model,
                           const RecorderOptions& options);

}  // namespace simrip
