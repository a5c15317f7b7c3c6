// SimRip — which endpoint a request path names.
#include "server/router.hpp"

#include <array>
#include <vector>

#include "server/query_string.hpp"

namespace simrip {
namespace {

struct Route {
  Endpoint endpoint;
  std::vector<std::string_view> segments;  //!< "{id}" or "{file}" captures one segment
};

const std::array<Route, 17>& Routes() {
  static const std::array<Route, 17> routes = {{
      {Endpoint::kHealth, {"v1", "health"}},
      {Endpoint::kEpisodes, {"v1", "episodes"}},
      {Endpoint::kWorld, {"v1", "world"}},
      {Endpoint::kWorldTrack, {"v1", "world", "track"}},
      {Endpoint::kObjects, {"v1", "objects"}},
      {Endpoint::kObject, {"v1", "objects", "{id}"}},
      {Endpoint::kTrack, {"v1", "objects", "{id}", "track"}},
      {Endpoint::kEvents, {"v1", "events"}},
      {Endpoint::kRelations, {"v1", "relations"}},
      {Endpoint::kRender, {"v1", "render"}},
      {Endpoint::kSimulate, {"v1", "simulate"}},
      {Endpoint::kCommands, {"v1", "commands"}},
      {Endpoint::kLive, {"v1", "live"}},
      {Endpoint::kOpenApi, {"v1", "openapi.json"}},
      {Endpoint::kFrames, {"v1", "frames"}},
      {Endpoint::kViewerPage, {""}},
      {Endpoint::kViewerFile, {"web", "{file}"}},
  }};
  return routes;
}

//! "/a/b" -> {"a","b"}; a segment with a bad escape stays raw, so it matches no fixed segment
//! and fails object-id parsing.
std::vector<std::string> Segments(std::string_view path) {
  std::vector<std::string> out;
  path.remove_prefix(1);
  while (true) {
    const std::size_t slash = path.find('/');
    const std::string_view raw = path.substr(0, slash);
    out.push_back(PercentDecode(raw).value_or(std::string(raw)));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return out;
}

}  // namespace

std::optional<RouteMatch> MatchRoute(std::string_view path) {
  if (path.empty() || path.front() != '/') return std::nullopt;
  const std::vector<std::string> segments = Segments(path);
  for (const Route& route : Routes()) {
    if (route.segments.size() != segments.size()) continue;
    RouteMatch match{route.endpoint, {}};
    bool matched = true;
    for (std::size_t i = 0; i < segments.size() && matched; ++i) {
      if (route.segments[i].starts_with('{')) {
        match.segment = segments[i];
      } else {
        matched = route.segments[i] == segments[i];
      }
    }
    if (matched) return match;
  }
  return std::nullopt;
}

std::string_view MethodOf(Endpoint endpoint) {
  const bool writes = endpoint == Endpoint::kFrames || endpoint == Endpoint::kSimulate || endpoint == Endpoint::kCommands;
  return writes ? "POST" : "GET";
}

}  // namespace simrip
