// SimRip — the API's endpoints, each declared once: method, path, parameters, answer. The
// OpenAPI test checks this table against server/openapi.json.
#include <optional>

#include "server/endpoint_commands.hpp"
#include "server/endpoint_events.hpp"
#include "server/endpoint_frames.hpp"
#include "server/endpoint_relations.hpp"
#include "server/endpoint_render.hpp"
#include "server/endpoint_server.hpp"
#include "server/endpoint_simulate.hpp"
#include "server/endpoint_world.hpp"
#include "server/endpoint_world_track.hpp"
#include "server/errors.hpp"
#include "server/handler.hpp"

namespace simrip {
namespace {

constexpr EndpointScope kServer = EndpointScope::kServer;

//! POST /v1/frames is served only where a frame sink takes the frames.
std::optional<Response> WithoutFrameSink(const HandlerOptions& options) {
  if (options.frames != nullptr) return std::nullopt;
  return ErrorResponse(404, "not_found", "this server takes no frames; POST /v1/frames is served by 'simrip ingest --serve'");
}

EndpointTable MakeApiEndpoints() {
  EndpointTable table;
  table.Add({"GET", "/v1/health", {}, EndpointScope::kEpisode, [](const EndpointCall& call) {
               return HealthEndpoint(*call.episode, call.catalog, call.options);
             }});
  table.Add({"GET", "/v1/episodes", {}, kServer, [](const EndpointCall& call) { return EpisodesEndpoint(call.catalog); }});
  table.Add({"GET", "/v1/world", {"t"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return WorldEndpoint(*call.episode, call.params, false); }});
  table.Add({"GET", "/v1/world/track", {"from", "to", "step"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return WorldTrackEndpoint(*call.episode, call.params); }});
  table.Add({"GET", "/v1/objects", {"t"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return WorldEndpoint(*call.episode, call.params, true); }});
  table.Add({"GET", "/v1/objects/{id}", {"t"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return ObjectEndpoint(*call.episode, call.params, call.segment); }});
  table.Add({"GET", "/v1/objects/{id}/track", {"from", "to", "step"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return TrackEndpoint(*call.episode, call.params, call.segment); }});
  table.Add({"GET", "/v1/events", {"from", "to", "type", "object"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return EventsEndpoint(*call.episode, call.params); }});
  table.Add({"GET", "/v1/relations", {"t", "viewer", "relation", "ref", "ref2", "eye", "look"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return RelationsEndpoint(*call.episode, call.params); }});
  table.Add({"GET", "/v1/render", {"t", "viewer", "width", "height", "eye", "look"}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return RenderEndpoint(*call.episode, call.params); }});
  table.Add({"POST", "/v1/simulate", {}, EndpointScope::kEpisode,
             [](const EndpointCall& call) { return SimulateEndpoint(call.request, *call.episode); }});
  table.Add({"POST", "/v1/commands", {}, EndpointScope::kEpisode, [](const EndpointCall& call) {
               return CommandsEndpoint(call.request, *call.episode, call.options);
             }});
  Endpoint live{"GET", "/v1/live", {"rate", "objects_only"}, EndpointScope::kEpisode,
                [](const EndpointCall& call) { return LiveEndpoint(call.query, ParamsOf(call.endpoint)); }};
  live.websocket = true;
  table.Add(std::move(live));
  table.Add({"GET", "/v1/openapi.json", {}, kServer, [](const EndpointCall&) { return OpenApiEndpoint(); }});
  Endpoint frames{"POST", "/v1/frames", {"t", "joints", "forces", "gripper"}, kServer, [](const EndpointCall& call) {
                    return FramesEndpoint(call.request, call.params, call.options);
                  }};
  frames.unavailable = WithoutFrameSink;
  frames.admit = [](const EndpointCall& call) { return AdmitFrame(call.request, call.options); };
  frames.refused = [](const HandlerOptions& options, std::string_view reason) {
    if (options.frames != nullptr) options.frames->CountRejected(reason);
  };
  table.Add(std::move(frames));
  table.Add({"GET", "/", {}, kServer, [](const EndpointCall&) { return InspectorFileEndpoint("index.html"); }});
  table.Add({"GET", "/web/{file}", {}, kServer,
             [](const EndpointCall& call) { return InspectorFileEndpoint(call.segment); }});
  return table;
}

}  // namespace

const EndpointTable& ApiEndpoints() {
  static const EndpointTable kTable = MakeApiEndpoints();
  return kTable;
}

}  // namespace simrip
