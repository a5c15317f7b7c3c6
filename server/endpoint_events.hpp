// SimRip — GET /v1/events: what the model noticed between two times, by type and object
// ("when did o3 leave the view": type=left_view&object=o3).
#pragma once

#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! Parameters from (default 0), to (default latest), type (an event type name), object (an id).
Response EventsEndpoint(const QueryService& service, const QueryParams& params);

}  // namespace simrip
