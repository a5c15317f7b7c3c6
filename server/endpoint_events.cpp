// SimRip — GET /v1/events.
#include "server/endpoint_events.hpp"

#include <array>

#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"

namespace simrip {
Response EventsEndpoint(const QueryService& service, const QueryParams& params) {
  const QueryResult<TimeRange> range = ParseTimeRange(params);
  if (!range) return ErrorResponse(range.error());
  const TimeSpec from = range->from, to = range->to;
  std::optional<EventType> type;
  if (const std::string* name = params.Find("type")) {
    type = ParseEventType(*name);
    if (!type) return BadRequest("type=" + name->substr(0, 40) + " is no event type; use one of " + JoinedNames(EventTypeNames()));
  }
  std::optional<ObjectId> object;
  if (const std::string* id = params.Find("object")) {
    const QueryResult<ObjectId> parsed = ParseId(*id);
    if (!parsed) return ErrorResponse(parsed.error());
    object = *parsed;
  }
  return Answer(service.Events(from, to, type, object), [](const std::vector<EventAtTime>& events) {
    nlohmann::json list = nlohmann::json::array();
    for (const EventAtTime& event : events) list.push_back(EventJson(event.t, event.event));
    return nlohmann::json{{"events", std::move(list)}};
  });
}

}  // namespace simrip
