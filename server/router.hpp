// SimRip — which endpoint a request path names.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace simrip {

//! The endpoints of API.md that this server implements.
enum class Endpoint { kHealth, kEpisodes, kWorld, kObjects, kObject, kTrack, kWorldTrack, kEvents, kRelations, kRender, kSimulate, kCommands, kLive, kOpenApi, kFrames,
  kViewerPage,   //!< GET /: the viewer page (web/index.html)
  kViewerFile,   //!< GET /web/{file}: the page's scripts and styles
};

//! The endpoint a path names, with its captured segment.
struct RouteMatch {
  Endpoint endpoint;  //!< which handler answers
  std::string segment;  //!< the decoded {id} of kObject and kTrack, or {file} of kViewerFile; unvalidated
};

//! Matches a path (no query string) segment by segment after percent-decoding each, so
//! "/v1/h%65alth" is /v1/health; nullopt when no endpoint has this path.
std::optional<RouteMatch> MatchRoute(std::string_view path);

//! The one method an endpoint answers: "POST" for the write endpoints, "GET" for the rest.
std::string_view MethodOf(Endpoint endpoint);

}  // namespace simrip
