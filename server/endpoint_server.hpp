// SimRip — the endpoints about the server itself: its health, its episodes, its API document,
// the inspector page's files, and GET /v1/live without a WebSocket handshake.
#pragma once

#include <span>
#include <string_view>

#include "query/episode_catalog.hpp"
#include "query/query_service.hpp"
#include "server/handler.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! GET /v1/health: the episode's status, the catalogue's size and, when ingesting, the tally.
Response HealthEndpoint(const QueryService& service, const EpisodeCatalog& catalog, const HandlerOptions& options);
//! GET /v1/episodes: every episode of the catalogue and the default one.
Response EpisodesEndpoint(const EpisodeCatalog& catalog);
//! GET /v1/openapi.json: server/openapi.json as built in.
Response OpenApiEndpoint();
//! GET / ("index.html") and GET /web/{file}: the inspector page and its files, as compiled in from web/.
Response InspectorFileEndpoint(std::string_view name);
//! GET /v1/live as a plain request: its parameters checked, then 426, as the session answers
//! the WebSocket handshakes itself. `query` is the raw query string, `allowed` the names it takes.
Response LiveEndpoint(std::string_view query, std::span<const std::string_view> allowed);

}  // namespace simrip
