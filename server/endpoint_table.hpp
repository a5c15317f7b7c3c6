// SimRip — the server's endpoints, each declared once: method, path, the query parameters it
// takes and the function that answers it. The handler routes by the table, the session asks it
// which paths are WebSockets, and the OpenAPI test checks it against the published document.
// The program that serves may add endpoints of its own (EndpointTable::Add).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "query/episode_catalog.hpp"
#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

struct HandlerOptions;
struct Endpoint;

//! What an endpoint answers from.
struct EndpointCall {
  const Endpoint& endpoint;  //!< the one answering
  const Request& request;
  const QueryParams& params;  //!< the query's parameters, already checked; `episode` taken out
  std::string_view query;     //!< the raw query string, without '?'
  const std::string& segment;  //!< the path's {captured} segment, decoded and unvalidated; "" when none
  const EpisodeCatalog& catalog;
  const QueryService* episode;  //!< the episode asked about (EndpointScope::kEpisode); else null
  const HandlerOptions& options;
};

//! Whether an endpoint answers about one episode (it takes `episode=`) or the server as a whole.
enum class EndpointScope { kEpisode, kServer };

struct Endpoint {
  std::string method;  //!< "GET" or "POST": the one method it answers
  std::string path;    //!< "/v1/objects/{id}": a {name} segment captures one path segment
  std::vector<std::string> params;  //!< the query parameters it takes; kEpisode adds `episode`
  EndpointScope scope = EndpointScope::kEpisode;
  std::function<Response(const EndpointCall&)> answer;
  //! Optional, before the method is checked: the refusal of a server that does not serve it.
  std::function<std::optional<Response>(const HandlerOptions&)> unavailable = {};
  //! Optional, after the method and before the parameters are checked: a write's token, a body's type.
  std::function<std::optional<Response>(const EndpointCall&)> admit = {};
  //! Optional: hears each refusal made before `answer` runs, by reason ("method", "bad_parameter",
  //! "payload_too_large"), for a tally.
  std::function<void(const HandlerOptions&, std::string_view reason)> refused = {};
  bool websocket = false;  //!< a GET the session upgrades; the handler answers the plain GETs
};

//! The endpoint a path names, with its captured segment.
struct EndpointMatch {
  const Endpoint* endpoint = nullptr;
  std::string segment;
};

class EndpointTable {
 public:
  //! Throws std::invalid_argument for a path that does not start with '/', another endpoint's
  //! path, a method other than GET and POST, or an endpoint without an answer.
  void Add(Endpoint endpoint);
  //! Matches a path (no query string) segment by segment after percent-decoding each, so
  //! "/v1/h%65alth" is /v1/health; nothing when no endpoint has this path.
  std::optional<EndpointMatch> Match(std::string_view path) const;
  const std::vector<Endpoint>& endpoints() const { return endpoints_; }

 private:
  std::vector<Endpoint> endpoints_;
  //! Each endpoint's path split into segments once, at Add, for matching.
  std::vector<std::vector<std::string>> patterns_;
};

//! The names an endpoint takes, `episode` included when it answers about one episode.
std::vector<std::string_view> ParamsOf(const Endpoint& endpoint);

}  // namespace simrip
