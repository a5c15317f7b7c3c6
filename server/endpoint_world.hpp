// SimRip — GET /v1/world, /v1/objects, /v1/objects/{id} and /v1/objects/{id}/track: the
// believed world and its objects at a time, and one object's track over a range.
#pragma once

#include <string>

#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! The track step when the request gives none: ten samples a second.
inline constexpr double kDefaultTrackStep = 0.1;

//! `t` (default latest): the whole world, or with `objects_only` just {"t","tick","objects"}.
Response WorldEndpoint(const QueryService& service, const QueryParams& params, bool objects_only);
//! `t` (default latest): object `id` ("o3") then.
Response ObjectEndpoint(const QueryService& service, const QueryParams& params, const std::string& id);
//! `from`, `to` (defaults 0 and latest), `step` (default kDefaultTrackStep): object `id`'s
//! samples, at most kMaxTrackSamples of them.
Response TrackEndpoint(const QueryService& service, const QueryParams& params, const std::string& id);

}  // namespace simrip
