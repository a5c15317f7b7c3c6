// SimRip — the pure request handler: routes by the endpoint table, refuses what no endpoint
// takes (path, method, parameters), and turns a failure inside into a 500.
#include "server/handler.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <string>

#include "server/endpoint_support.hpp"
#include "server/errors.hpp"

namespace simrip {
namespace {

//! The episode a request's `episode` parameter names (taken out of `params`), or the default.
QueryResult<std::shared_ptr<const QueryService>> EpisodeOf(QueryParams& params, const EpisodeCatalog& catalog) {
  const std::optional<std::string> id = params.Take("episode");
  if (id && id->empty()) {
    return std::unexpected(BadRequestError("episode= is empty; give an id from /v1/episodes, or leave it out for the default"));
  }
  return catalog.Find(id.value_or(""));
}

Response MethodNotAllowed(const Request& request, const Endpoint& endpoint) {
  Response response = ErrorResponse(
      405, "method_not_allowed",
      "method " + request.method.substr(0, 20) + " is not allowed here; use " + endpoint.method);
  response.headers.emplace_back("Allow", endpoint.method);
  return response;
}

Response Dispatch(const Request& request, const EpisodeCatalog& catalog, const HandlerOptions& options) {
  const std::string_view target = request.target;
  const std::size_t question = target.find('?');
  const std::string_view path = target.substr(0, question);
  const std::string_view query =
      question == std::string_view::npos ? std::string_view() : target.substr(question + 1);

  const std::optional<EndpointMatch> match = EndpointsOf(options).Match(path);
  if (!match) {
    return ErrorResponse(404, "not_found",
                         "no endpoint at '" + std::string(path.substr(0, 80)) +
                             "'; the API is described at /v1/openapi.json");
  }
  const Endpoint& endpoint = *match->endpoint;
  const auto refuse = [&](std::string_view reason, Response response) {
    if (endpoint.refused) endpoint.refused(options, reason);
    return response;
  };
  if (endpoint.unavailable) {
    if (auto refusal = endpoint.unavailable(options)) return *refusal;
  }
  if (request.method != endpoint.method) return refuse("method", MethodNotAllowed(request, endpoint));
  QueryResult<QueryParams> params = QueryParams::Parse(query);
  if (!params) return refuse("bad_parameter", ErrorResponse(params.error()));
  std::shared_ptr<const QueryService> episode;
  if (endpoint.scope == EndpointScope::kEpisode) {
    QueryResult<std::shared_ptr<const QueryService>> found = EpisodeOf(*params, catalog);
    if (!found) return ErrorResponse(found.error());
    episode = std::move(*found);
  }
  const EndpointCall call{endpoint, request, *params, query, match->segment, catalog, episode.get(), options};
  if (endpoint.admit) {
    if (auto refusal = endpoint.admit(call)) return *refusal;
  }
  const std::vector<std::string_view> allowed(endpoint.params.begin(), endpoint.params.end());
  if (auto refused = CheckParams(*params, endpoint.method + " " + std::string(path), allowed)) {
    return refuse("bad_parameter", *refused);
  }
  return endpoint.answer(call);
}

}  // namespace

Response Handle(const Request& request, const QueryService& service, const HandlerOptions& options) {
  return Handle(request, SingleEpisode(service), options);
}

Response Handle(const Request& request, const EpisodeCatalog& catalog, const HandlerOptions& options) {
  Response response;
  try {
    response = Dispatch(request, catalog, options);
  } catch (const std::exception& error) {
    response = ErrorResponse(500, "internal",
                             std::string("the server failed answering this request: ") +
                                 error.what() + "; retry, and report it if it persists");
  }
  // Answers about the episode change while it is recorded; only the API document sets its own.
  const bool has_cache_control = std::any_of(
      response.headers.begin(), response.headers.end(),
      [](const auto& header) { return header.first == "Cache-Control"; });
  if (!has_cache_control) response.headers.emplace_back("Cache-Control", "no-store");
  return response;
}

}  // namespace simrip
