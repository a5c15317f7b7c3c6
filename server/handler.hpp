// SimRip — the pure request handler: one Request in, one Response out, no sockets.
#pragma once

#include <cstddef>

#include <string>

#include "query/episode_catalog.hpp"
#include "query/query_service.hpp"
#include "server/command_sink.hpp"
#include "server/frame_sink.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! The track step when the request gives none: ten samples a second.
inline constexpr double kDefaultTrackStep = 0.1;

//! What a server that takes writes adds to the read-only API.
struct HandlerOptions {
  //! Takes POST /v1/frames (simrip ingest --serve) and adds "ingest" to /v1/health; without a
  //! sink, /v1/frames is not found.
  FrameSink* frames = nullptr;
  //! Non-empty: write endpoints need "Authorization: Bearer TOKEN" (401 otherwise).
  std::string token;
  //! Carries out POST /v1/commands on a robot (simrip demo's plant); without a sink,
  //! /v1/commands answers 404 not_found.
  CommandSink* commands = nullptr;
};

//! Answers `request` per API.md from the episode of `catalog` its `episode` parameter names
//! (the default when absent). Never throws: a failure inside becomes a 500 with the JSON error
//! body. Safe to call from many threads if the catalog and the sinks are.
Response Handle(const Request& request, const EpisodeCatalog& catalog, const HandlerOptions& options = {});
//! Handle over one episode: `service`'s.
Response Handle(const Request& request, const QueryService& service, const HandlerOptions& options = {});

}  // namespace simrip
