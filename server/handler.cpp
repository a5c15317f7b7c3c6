// SimRip — the pure request handler: one Request in, one Response out, no sockets.
#include "server/handler.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/endpoint_commands.hpp"
#include "server/endpoint_events.hpp"
#include "server/endpoint_relations.hpp"
#include "server/endpoint_render.hpp"
#include "server/endpoint_simulate.hpp"
#include "server/endpoint_support.hpp"
#include "server/endpoint_world_track.hpp"
#include "server/errors.hpp"
#include "server/json_body.hpp"
#include "server/json_views.hpp"
#include "server/live_options.hpp"
#include "server/openapi.hpp"
#include "server/query_string.hpp"
#include "server/router.hpp"
#include "web/web_assets.hpp"

namespace simrip {
namespace {

//! The parameters the endpoints answered in this file take; anything else is refused, so a
//! typo ("tt=5") does not silently mean "latest". Endpoints in files of their own check theirs.
std::vector<std::string_view> AllowedParams(Endpoint endpoint) {
  switch (endpoint) {
    case Endpoint::kWorld:
    case Endpoint::kObjects:
    case Endpoint::kObject: return {"t"};
    case Endpoint::kTrack: return {"from", "to", "step"};
    case Endpoint::kFrames: return {"t", "joints", "forces", "gripper"};
    default: return {};
  }
}

Response Health(const QueryService& service, const EpisodeCatalog& catalog, const HandlerOptions& options) {
  return Answer(service.Status(), [&](const EpisodeStatus& status) {
    nlohmann::json health = HealthJson(status);
    health["episodes"] = catalog.size();
    if (options.frames != nullptr) health["ingest"] = IngestJson(options.frames->Tally());
    return health;
  });
}

// --- POST /v1/frames ----------------------------------------------------------------------

//! "image/png" or "image/jpeg" from a Content-Type such as "Image/PNG; q=1"; "" for others.
std::string MediaTypeOf(std::string_view content_type) {
  std::string type(content_type.substr(0, content_type.find(';')));
  while (!type.empty() && std::isspace(static_cast<unsigned char>(type.back()))) type.pop_back();
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  return type == "image/png" || type == "image/jpeg" ? type : "";
}

//! A comma-separated list of decimals: "0.1,-0.2,3e-1".
QueryResult<std::vector<double>> ParseList(std::string_view name, std::string_view text) {
  std::vector<double> values;
  while (true) {
    const std::size_t comma = text.find(',');
    const QueryResult<double> value = ParseDecimal(name, text.substr(0, comma));
    if (!value) return std::unexpected(value.error());
    values.push_back(*value);
    if (values.size() > 64) {
      return std::unexpected(QueryError{QueryError::Code::kBadRequest, std::string(name) + " has too many values"});
    }
    if (comma == std::string_view::npos) return values;
    text.remove_prefix(comma + 1);
  }
}

Response Frames(const Request& request, const QueryParams& params, const HandlerOptions& options) {
  FrameSink& sink = *options.frames;
  const auto refuse = [&](std::string_view reason, Response response) {
    sink.CountRejected(reason);
    return response;
  };
  if (!HasToken(request, options.token)) return refuse("unauthorized", Unauthorized("POST /v1/frames"));
  const std::string media_type = MediaTypeOf(request.content_type);
  if (media_type.empty()) {
    return refuse("media_type", ErrorResponse(415, "unsupported_media_type",
                                              "Content-Type '" + request.content_type.substr(0, 40) +
                                                  "' is not an image this server decodes; send image/png or image/jpeg"));
  }
  if (auto refused = CheckParams(params, "POST /v1/frames", AllowedParams(Endpoint::kFrames))) {
    return refuse("bad_parameter", *refused);
  }
  FrameUpload upload;
  const std::string* t = params.Find("t");
  const std::string* joints = params.Find("joints");
  if (t == nullptr || joints == nullptr) {
    return refuse("bad_parameter", BadRequest(std::string(t == nullptr ? "t" : "joints") +
                                              " is required: POST /v1/frames?t=SECONDS&joints=a,b,c,d,e,f,g"));
  }
  const auto fail = [&](const QueryError& error) { return refuse("bad_parameter", ErrorResponse(error)); };
  const QueryResult<double> time = ParseDecimal("t", *t);
  if (!time) return fail(time.error());
  upload.t = *time;
  auto angles = ParseList("joints", *joints);
  if (!angles) return fail(angles.error());
  upload.joints = std::move(*angles);
  if (const std::string* forces = params.Find("forces")) {
    auto values = ParseList("forces", *forces);
    if (!values) return fail(values.error());
    upload.forces = std::move(*values);
  }
  if (const std::string* gripper = params.Find("gripper")) {
    const QueryResult<double> value = ParseDecimal("gripper", *gripper);
    if (!value) return fail(value.error());
    upload.gripper = *value;
  }
  upload.media_type = media_type;
  upload.body = request.body;
  const auto accepted = sink.Accept(upload);
  if (!accepted) return ErrorResponse(accepted.error().status, accepted.error().code, accepted.error().message);
  return JsonResponse(200, FrameAcceptedJson(*accepted));
}

//! GET /v1/live without a WebSocket handshake: the session answers the handshakes itself.
Response UpgradeRequired() {
  Response refusal = ErrorResponse(426, "upgrade_required",
                                   "GET /v1/live is a WebSocket; send 'Connection: Upgrade' and 'Upgrade: websocket' "
                                   "with a Sec-WebSocket-Key, as WebSocket clients do");
  refusal.headers.emplace_back("Upgrade", "websocket");
  return refusal;
}

Response Episodes(const EpisodeCatalog& catalog) {
  const QueryResult<std::string> fallback = catalog.DefaultId();
  if (!fallback) return ErrorResponse(fallback.error());
  return Answer(catalog.List(), [&](const std::vector<EpisodeInfo>& episodes) {
    nlohmann::json listed = nlohmann::json::array();
    for (const EpisodeInfo& episode : episodes) listed.push_back(EpisodeJson(episode));
    return nlohmann::json{{"episodes", std::move(listed)}, {"default", *fallback}};
  });
}

//! The episode a request's `episode` parameter names (taken out of `params`), or the default.
QueryResult<std::shared_ptr<const QueryService>> EpisodeOf(QueryParams& params, const EpisodeCatalog& catalog) {
  const std::optional<std::string> id = params.Take("episode");
  if (id && id->empty()) {
    return std::unexpected(BadRequestError("episode= is empty; give an id from /v1/episodes, or leave it out for the default"));
  }
  return catalog.Find(id.value_or(""));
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
  const QueryResult<TimeRange> range = ParseTimeRange(params);
  if (!range) return ErrorResponse(range.error());
  const TimeSpec from = range->from, to = range->to;
  const QueryResult<double> step = ParseStep(params, kDefaultTrackStep);
  if (!step) return ErrorResponse(step.error());
  const QueryResult<EpisodeStatus> episode = service.Status();
  if (!episode) return ErrorResponse(episode.error());
  if (episode->latest_tick < 0) {
    return ErrorResponse({QueryError::Code::kAfterLatest, "the episode has no committed tick yet; ask again in a moment"});
  }
  const double from_s = from.latest ? episode->t_latest : from.seconds;
  const double to_s = to.latest ? episode->t_latest : to.seconds;
  if (from_s > to_s) {
    return BadRequest("from (t=" + nlohmann::json(from_s).dump() + ") is after to (t=" +
                      nlohmann::json(to_s).dump() + "); give from <= to");
  }
  const double count = SampleCount(from_s, to_s, episode->t_latest, *step);
  if (count > static_cast<double>(kMaxTrackSamples)) {
    const std::string shown = count < 1e15 ? std::to_string(static_cast<long long>(count))
                                           : std::string("over 10^15");
    return BadRequest("this track would have " + shown + " samples, more than the limit of " +
                      std::to_string(kMaxTrackSamples) +
                      "; use a larger step or a shorter from..to range");
  }
  return Answer(service.Track(*object, from, to, *step),
                [&](const std::vector<TrackSample>& samples) {
                  return TrackJson(*object, samples);
                });
}

//! GET / and GET /web/{file}: the viewer page and its files, as compiled in from web/.
Response ViewerFile(std::string_view name) {
  const std::optional<WebAsset> asset = FindWebAsset(name);
  if (!asset) {
    return ErrorResponse(404, "not_found",
                         "the viewer has no file '" + std::string(name.substr(0, 80)) + "'; the page is at /");
  }
  Response response;
  response.content_type = std::string(asset->content_type);
  response.body = std::string(asset->body);
  // Fixed for the life of the binary, as the API document.
  response.headers.emplace_back("Cache-Control", "max-age=300");
  return response;
}

Response OpenApi() {
  Response response;
  response.content_type = "application/json";
  response.body = std::string(OpenApiDocument());
  // Fixed for the life of the binary; a short max-age still picks up an upgraded server.
  response.headers.emplace_back("Cache-Control", "max-age=300");
  return response;
}

Response Dispatch(const Request& request, const EpisodeCatalog& catalog, const HandlerOptions& options) {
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
  const bool frames = route->endpoint == Endpoint::kFrames;
  if (frames && options.frames == nullptr) {
    return ErrorResponse(404, "not_found",
                         "this server takes no frames; POST /v1/frames is served by 'simrip ingest --serve'");
  }
  const std::string allowed(MethodOf(route->endpoint));
  if (request.method != allowed) {
    Response response = ErrorResponse(
        405, "method_not_allowed",
        "method " + request.method.substr(0, 20) + " is not allowed here; use " + allowed);
    response.headers.emplace_back("Allow", allowed);
    if (frames) options.frames->CountRejected("method");
    return response;
  }
  QueryResult<QueryParams> params = QueryParams::Parse(query);
  if (!params) {
    if (frames) options.frames->CountRejected("bad_parameter");
    return ErrorResponse(params.error());
  }
  if (frames) return Frames(request, *params, options);
  const auto checked = [&](auto answer) -> Response {
    if (auto refused = CheckParams(*params, "GET " + std::string(path), AllowedParams(route->endpoint))) {
      return *refused;
    }
    return answer();
  };
  // The answers about the server as a whole; every other endpoint is about one episode.
  if (route->endpoint == Endpoint::kEpisodes) return checked([&] { return Episodes(catalog); });
  if (route->endpoint == Endpoint::kOpenApi) return checked([] { return OpenApi(); });
  if (route->endpoint == Endpoint::kViewerPage) return checked([] { return ViewerFile("index.html"); });
  if (route->endpoint == Endpoint::kViewerFile) return checked([&] { return ViewerFile(route->segment); });
  const QueryResult<std::shared_ptr<const QueryService>> episode = EpisodeOf(*params, catalog);
  if (!episode) return ErrorResponse(episode.error());
  const QueryService& service = **episode;
  switch (route->endpoint) {
    case Endpoint::kHealth: return checked([&] { return Health(service, catalog, options); });
    case Endpoint::kWorld: return checked([&] { return World(service, *params, false); });
    case Endpoint::kObjects: return checked([&] { return World(service, *params, true); });
    case Endpoint::kObject: return checked([&] { return Object(service, *params, route->segment); });
    case Endpoint::kTrack: return checked([&] { return Track(service, *params, route->segment); });
    case Endpoint::kWorldTrack: return WorldTrackEndpoint(service, *params);
    case Endpoint::kEvents: return EventsEndpoint(service, *params);
    case Endpoint::kRelations: return RelationsEndpoint(service, *params);
    case Endpoint::kRender: return RenderEndpoint(service, *params);
    case Endpoint::kSimulate: return SimulateEndpoint(request, *params, service);
    case Endpoint::kCommands:
      if (auto refused = CheckParams(*params, "POST /v1/commands", {})) return *refused;
      return CommandsEndpoint(request, service, options);
    case Endpoint::kLive: {
      const QueryResult<LiveOptions> live = ParseLiveOptions(query);
      return live ? UpgradeRequired() : ErrorResponse(live.error());
    }
    case Endpoint::kEpisodes:
    case Endpoint::kOpenApi:
    case Endpoint::kViewerPage:
    case Endpoint::kViewerFile:
    case Endpoint::kFrames: break;  // answered above
  }
  return ErrorResponse(500, "internal", "unrouted endpoint; report this as a server bug");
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
