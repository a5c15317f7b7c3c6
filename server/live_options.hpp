// SimRip — what a client asks of GET /v1/live: its parameters, checked by the handler for a
// plain GET and by the session before a WebSocket handshake.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "query/query_service.hpp"

namespace simrip {

inline constexpr double kLiveDefaultRate = 10.0;  //!< states per second when `rate` is absent
inline constexpr double kLiveMinRate = 0.1;       //!< below it: 400 (a poll every 10 s at most)
inline constexpr double kLiveMaxRate = 50.0;      //!< above it: 400 (the recorder commits ~100 Hz)

//! What a client asks of its stream.
struct LiveOptions {
  double rate = kLiveDefaultRate;  //!< polls per second; each new tick is sent once
  bool objects_only = false;       //!< send {"t","tick","objects"} instead of the whole world
  std::string episode;             //!< which episode to follow; empty: the server's default
};

//! Parses the query string of /v1/live (without '?'): `rate` (decimal in
//! [kLiveMinRate, kLiveMaxRate]), `objects_only` (absent, empty, "true" or "false") and
//! `episode`. A name not in `allowed` (the endpoint table's: those three) is a kBadRequest
//! whose message says what to send.
QueryResult<LiveOptions> ParseLiveOptions(std::string_view query, std::span<const std::string_view> allowed);

}  // namespace simrip
