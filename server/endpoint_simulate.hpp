// SimRip — POST /v1/simulate: what if the world at t were changed (an object removed, moved or
// pushed)? The state at t is restored into a private world and stepped ahead; the answer is
// the predicted tracks and events. Never alters the stored episode or the live world.
#pragma once

#include "query/query_service.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! Takes no query parameters; the body is JSON {"t":T|"latest","horizon":H,"step":S,
//! "changes":[{"action":"remove"|"move"|"push","object":ID,"position"|"velocity":[x,y,z]}]}
//! (t default latest, step default 0.1 s, changes default none). Answers {"t","tick","horizon",
//! "step","tracks":[{"id","samples":[{"t","tick","position","velocity","status"}]}],"events"}.
Response SimulateEndpoint(const Request& request, const QueryService& service);

}  // namespace simrip
