// SimRip — the pure request handler: one Request in, one Response out, no sockets.
#include "server/handler.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/errors.hpp"
#include "server/json_body.hpp"
#include "server/json_views.hpp"
#include "server/openapi.hpp"
#include "server/query_string.hpp"
#include "server/router.hpp"

namespace simrip {
namespace {

Response BadRequest(std::string message) {
  return ErrorResponse(400, "bad_request", message);
}

//! Object ids are canonical "o7": "o07" would name the same object twice, so it is refused.
QueryResult<ObjectId> ParseId(const std::string& text) {
  const std::optional<ObjectId> id = ParseObjectId(text);
  if (!id || FormatObjectId(*id) != text) {
    return std::unexpected(QueryError{
        QueryError::Code::kUnknownObject,
        "'" + text.substr(0, 40) + "' is not an object id; ids look like o7 (see /v1/objects)"});
  }
  return *id;
}

//! The parameters each endpoint takes; anything else is refused, so a typo ("tt=5") does
//! not silently mean "latest".
std::vector<std::string_view> AllowedParams(Endpoint endpoint) {
  switch (endpoint) {
    case Endpoint::kWorld:
    case Endpoint::kObjects:
    case Endpoint::kObject: return {"t"};
    case Endpoint::kTrack: return {"from", "to", "step"};
    case Endpoint::kHealth:
    case Endpoint::kEpisodes:
    case Endpoint::kOpenApi: return {};
  }
  return {};
}

std::optional<Response> CheckParams(const QueryParams& params, std::string_view path,
                                    const std::vector<std::string_view>& allowed) {
  const std::optional<std::string> unknown = params.FirstUnknown(allowed);
  if (!unknown) return std::nullopt;
  std::string takes;
  for (std::string_view name : allowed) takes += (takes.empty() ? "" : ", ") + std::string(name);
  return BadRequest("unknown parameter '" + unknown->substr(0, 40) + "' for GET " +
                    std::string(path) + "; it takes " +
                    (takes.empty() ? std::string("no parameters") : takes));
}

template <typename T, typename Encode>
Response Answer(const QueryResult<T>& result, Encode encode) {
  if (!result) return ErrorResponse(result.error());
  return JsonResponse(200, encode(*result));
}

Response Health(const QueryService& service) {
  return Answer(service.Status(), HealthJson);
}

Response Episodes(const QueryService& service) {
  return Answer(service.Episode(), [](const EpisodeInfo& episode) {
    return nlohmann::json{{"episodes", nlohmann::json::array({EpisodeJson(episode)})}};
  });
}

Response World(const QueryService& service, const QueryParams& params, bool objects_only) {
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  return Answer(service.WorldAt(*t), objects_only ? ObjectsJson : WorldJson);
}

Response Object(const QueryService& service, const QueryParams& params, const std::string& id) {
  const QueryResult<ObjectId> object = ParseId(id);
  if (!object) return ErrorResponse(object.error());
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  return Answer(service.ObjectAt(*object, *t), ObjectAtTimeJson);
}

//! The number of samples the service would return, counting only the recorded part of
//! [from, to]: requests reaching outside history are left to the service to refuse.
double SampleCount(double from, double to, double t_latest, double step) {
  const double low = std::max(from, 0.0);
  const double high = std::min(to, t_latest);
  if (high < low) return 0.0;
  // A small tolerance so that 0..1 step 0.1 counts 11 despite rounding in (high-low)/step.
  return std::floor((high - low) / step + 1e-9) + 1.0;
}

Response Track(const QueryService& service, const QueryParams& params, const std::string& id) {
  const QueryResult<ObjectId> object = ParseId(id);
  if (!object) return ErrorResponse(object.error());
  QueryResult<TimeSpec> from = TimeSpec::At(0.0);
  if (params.Find("from") != nullptr) from = ParseTime(params, "from");
  if (!from) return ErrorResponse(from.error());
  const QueryResult<TimeSpec> to = ParseTime(params, "to");
  if (!to) return ErrorResponse(to.error());
  double step = kDefaultTrackStep;
  if (const std::string* text = params.Find("step")) {
    const QueryResult<double> parsed = ParseDecimal("step", *text);
    if (!parsed) return ErrorResponse(parsed.error());
    if (*parsed <= 0.0) {
      return BadRequest("step=" + text->substr(0, 40) +
                        " must be greater than 0; give seconds between samples, e.g. step=0.1");
    }
    step = *parsed;
  }
  const QueryResult<EpisodeStatus> episode = service.Status();
  if (!episode) return ErrorResponse(episode.error());
  if (episode->latest_tick < 0) {
    return ErrorResponse({QueryError::Code::kAfterLatest, "the episode has no committed tick yet; ask again in a moment"});
  }
  const double from_s = from->latest ? episode->t_latest : from->seconds;
  const double to_s = to->latest ? episode->t_latest : to->seconds;
  if (from_s > to_s) {
    return BadRequest("from (t=" + nlohmann::json(from_s).dump() + ") is after to (t=" +
                      nlohmann::json(to_s).dump() + "); give from <= to");
  }
  const double count = SampleCount(from_s, to_s, episode->t_latest, step);
  if (count > static_cast<double>(kMaxTrackSamples)) {
    const std::string shown = count < 1e15 ? std::to_string(static_cast<long long>(count))
                                           : std::string("over 10^15");
    return BadRequest("this track would have " + shown + " samples, more than the limit of " +
                      std::to_string(kMaxTrackSamples) +
                      "; use a larger step or a shorter from..to range");
  }
  return Answer(service.Track(*object, *from, *to, step),
                [&](const std::vector<TrackSample>& samples) {
                  return TrackJson(*object, samples);
                });
}

Response OpenApi() {
  Response response;
  response.content_type = "application/json";
  response.body = std::string(OpenApiDocument());
  // Fixed for the life of the binary; a short max-age still picks up an upgraded server.
  response.headers.emplace_back("Cache-Control", "max-age=300");
  return response;
}

Response Dispatch(const Request& request, const QueryService& service) {
  const std::string_view target = request.target;
  const std::size_t question = target.find('?');
  const std::string_view path = target.substr(0, question);
  const std::string_view query =
      question == std::string_view::npos ? std::string_view() : target.substr(question + 1);

  const std::optional<RouteMatch> route = MatchRoute(path);
  if (!route) {
    return ErrorResponse(404, "not_found",
                         "no endpoint at '" + std::string(path.substr(0, 80)) +
                             "'; the API is described at /v1/openapi.json");
  }
  if (request.method != "GET") {
    Response response = ErrorResponse(
        405, "method_not_allowed",
        "method " + request.method.substr(0, 20) + " is not allowed here; use GET");
    response.headers.emplace_back("Allow", "GET");
    return response;
  }
  const QueryResult<QueryParams> params = QueryParams::Parse(query);
  if (!params) return ErrorResponse(params.error());

  if (auto refused = CheckParams(*params, path, AllowedParams(route->endpoint))) {
    return *refused;
  }
  switch (route->endpoint) {
    case Endpoint::kHealth: return Health(service);
    case Endpoint::kEpisodes: return Episodes(service);
    case Endpoint::kWorld: return World(service, *params, false);
    case Endpoint::kObjects: return World(service, *params, true);
    case Endpoint::kObject: return Object(service, *params, route->object_id);
    case Endpoint::kTrack: return Track(service, *params, route->object_id);
    case Endpoint::kOpenApi: return OpenApi();
  }
  return ErrorResponse(500, "internal", "unrouted endpoint; report this as a server bug");
}

}  // namespace

Response Handle(const Request& request, const QueryService& service) {
  Response response;
  try {
    response = Dispatch(request, service);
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
