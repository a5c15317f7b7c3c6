// SimRip — how every JSON answer is serialised.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "server/http_message.hpp"

namespace simrip {

//! A JSON response: compact, with invalid UTF-8 replaced rather than thrown on, since error
//! messages echo client input and names come from perception.
Response JsonResponse(int status, const nlohmann::json& body);

}  // namespace simrip
