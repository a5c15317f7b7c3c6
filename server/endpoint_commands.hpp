// SimRip — POST /v1/commands: the robot acts on an object of the mental model ("touch o3",
// "weigh o1", "put it next to o2") and answers when done with the outcome.
#pragma once

#include "query/query_service.hpp"
#include "server/handler.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! The body is {"action":A, ...}; objects are resolved at the latest tick of the model, never
//! from the plant. Statuses: 200 carried out (succeeded or failed, with the reason), 400 a
//! malformed body, 401 without the token, 404 no robot (not_found) or unknown object, 409 the
//! robot busy (robot_busy), the object gone (object_gone), holding another (not_holding) or the
//! robot stopped (robot_stopped).
Response CommandsEndpoint(const Request& request, const QueryService& service, const HandlerOptions& options);

}  // namespace simrip
