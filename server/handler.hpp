// SimRip — the pure request handler: one Request in, one Response out, no sockets.
#pragma once

#include <cstddef>

#include "query/query_service.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! The track step when the request gives none: ten samples a second.
inline constexpr double kDefaultTrackStep = 0.1;

//! Answers `request` from `service` per API.md. Never throws: a failure inside becomes a 500
//! with the JSON error body. Safe to call from many threads if `service` is.
Response Handle(const Request& request, const QueryService& service);

}  // namespace simrip
