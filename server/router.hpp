// SimRip — which endpoint a request path names.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace simrip {

enum class Endpoint { kHealth, kEpisodes, kWorld, kObjects, kObject, kTrack, kOpenApi };

struct RouteMatch {
  Endpoint endpoint;
  std::string object_id;  //!< the decoded {id} segment for kObject and kTrack, unvalidated
};

//! Matches a path (no query string) segment by segment after percent-decoding each, so
//! "/v1/h%65alth" is /v1/health; nullopt when no endpoint has this path.
std::optional<RouteMatch> MatchRoute(std::string_view path);

}  // namespace simrip
