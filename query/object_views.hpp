// SimRip — the API's views of objects and the robot, built from stored or re-simulated state.
// Both paths round the same way (micrometres), so a track row and a re-simulation agree.
#pragma once

#include "query/episode_clock.hpp"
#include "query/query_service.hpp"
#include "schema/episode_rows.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

ObjectView ViewOf(const ObjectState& object, const EpisodeClock& clock);
ObjectView ViewOf(const ObjectRow& object, const TrackRow& row, const EpisodeClock& clock);
WorldView ViewOf(const WorldState& state, const WorldModel& model);

}  // namespace simrip
