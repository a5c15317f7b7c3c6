// SimRip — the JSON shapes of the API (server/openapi.json), built from the query service's views.
#pragma once

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "query/query_service.hpp"
#include "ports/frame_sink.hpp"

namespace simrip {

//! OBJECT: {"id","shape","color","size","mass","position","velocity","status","last_seen",
//! "weight"}.
nlohmann::json ObjectJson(const ObjectView& object);

//! GET /v1/world: {"t","tick","objects","robot"|null,"user"|null}.
nlohmann::json WorldJson(const WorldView& world);

//! GET /v1/objects: {"t","tick","objects"}.
nlohmann::json ObjectsJson(const WorldView& world);

//! GET /v1/objects/{id}: OBJECT plus "t" and "tick".
nlohmann::json ObjectAtTimeJson(const ObjectAtTime& answer);

//! GET /v1/objects/{id}/track: {"id","samples":[{"t","tick","position","status"}]}.
nlohmann::json TrackJson(ObjectId id, const std::vector<TrackSample>& samples);
//! {"t","tick","type","object"?,"other"?}: "object" is absent for events about no object
//! (user_moved), "other" only for the second partner of a collision.
nlohmann::json EventJson(double t, const Event& event);

//! One entry of GET /v1/episodes.
nlohmann::json EpisodeJson(const EpisodeInfo& episode);

//! GET /v1/health: {"status":"ok","episode","t_latest","recording"}.
nlohmann::json HealthJson(const EpisodeStatus& episode);

//! "ingest" in /v1/health while ingesting: {"accepted","rejected","rejected_by":{reason:N}}.
nlohmann::json IngestJson(const IngestTally& tally);

//! POST /v1/frames: {"t","tick","frame_t","accepted":true,"objects"}.
nlohmann::json FrameAcceptedJson(const FrameAccepted& frame);

}  // namespace simrip
