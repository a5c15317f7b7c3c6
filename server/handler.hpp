// SimRip — the pure request handler: one Request in, one Response out, no sockets.
#pragma once

#include <string>

#include "ports/command_sink.hpp"
#include "ports/frame_sink.hpp"
#include "query/episode_catalog.hpp"
#include "query/query_service.hpp"
#include "server/endpoint_table.hpp"
#include "server/http_message.hpp"

namespace simrip {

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
  //! The endpoints served; null is the API's own (ApiEndpoints()). A program adds its own to a
  //! copy of those.
  const EndpointTable* endpoints = nullptr;
};

//! The API's endpoints, as server/openapi.json describes them.
const EndpointTable& ApiEndpoints();

//! The table `options` serves.
inline const EndpointTable& EndpointsOf(const HandlerOptions& options) {
  return options.endpoints != nullptr ? *options.endpoints : ApiEndpoints();
}

//! Answers `request` by the endpoint table from the episode of `catalog` its `episode`
//! parameter names (the default when absent). Never throws: a failure inside becomes a 500
//! with the JSON error body. Safe to call from many threads if the catalog and the sinks are.
Response Handle(const Request& request, const EpisodeCatalog& catalog, const HandlerOptions& options = {});
//! Handle over one episode: `service`'s.
Response Handle(const Request& request, const QueryService& service, const HandlerOptions& options = {});

}  // namespace simrip
