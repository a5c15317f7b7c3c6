// SimRip — GET /v1/world/track: replay, the whole mental model between two times at a step
// ("show me what happened from t=10 to t=20").
#pragma once

#include <cstddef>

#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! A world track longer than this is refused: each sample is a whole world.
inline constexpr std::size_t kMaxWorldSamples = 2'000;

//! Parameters from (default 0), to (default latest), step (seconds, default 0.1).
Response WorldTrackEndpoint(const QueryService& service, const QueryParams& params);

}  // namespace simrip
