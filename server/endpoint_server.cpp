// SimRip — the endpoints about the server itself.
#include "server/endpoint_server.hpp"

#include <nlohmann/json.hpp>

#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"
#include "server/live_options.hpp"
#include "server/openapi.hpp"
#include "web/web_assets.hpp"

namespace simrip {

Response HealthEndpoint(const QueryService& service, const EpisodeCatalog& catalog, const HandlerOptions& options) {
  return Answer(service.Status(), [&](const EpisodeStatus& status) {
    nlohmann::json health = HealthJson(status);
    health["episodes"] = catalog.size();
    if (options.frames != nullptr) health["ingest"] = IngestJson(options.frames->Tally());
    if (options.commands != nullptr) health["clock"] = options.commands->lock_step() ? "lock_step" : "real_time";
    return health;
  });
}

Response EpisodesEndpoint(const EpisodeCatalog& catalog) {
  const QueryResult<std::string> fallback = catalog.DefaultId();
  if (!fallback) return ErrorResponse(fallback.error());
  return Answer(catalog.List(), [&](const std::vector<EpisodeInfo>& episodes) {
    nlohmann::json listed = nlohmann::json::array();
    for (const EpisodeInfo& episode : episodes) listed.push_back(EpisodeJson(episode));
    return nlohmann::json{{"episodes", std::move(listed)}, {"default", *fallback}};
  });
}

Response OpenApiEndpoint() {
  Response response;
  response.content_type = "application/json";
  response.body = std::string(OpenApiDocument());
  // Fixed for the life of the binary; a short max-age still picks up an upgraded server.
  response.headers.emplace_back("Cache-Control", "max-age=300");
  return response;
}

Response InspectorFileEndpoint(std::string_view name) {
  const std::optional<WebAsset> asset = FindWebAsset(name);
  if (!asset) {
    return ErrorResponse(404, "not_found",
                         "the inspector has no file '" + std::string(name.substr(0, 80)) + "'; the page is at /");
  }
  Response response;
  response.content_type = std::string(asset->content_type);
  response.body = std::string(asset->body);
  // Fixed for the life of the binary, as the API document.
  response.headers.emplace_back("Cache-Control", "max-age=300");
  return response;
}

Response LiveEndpoint(std::string_view query, std::span<const std::string_view> allowed) {
  const QueryResult<LiveOptions> live = ParseLiveOptions(query, allowed);
  if (!live) return ErrorResponse(live.error());
  Response refusal = ErrorResponse(426, "upgrade_required",
                                   "GET /v1/live is a WebSocket; send 'Connection: Upgrade' and 'Upgrade: websocket' "
                                   "with a Sec-WebSocket-Key, as WebSocket clients do");
  refusal.headers.emplace_back("Upgrade", "websocket");
  return refusal;
}

}  // namespace simrip
