// SimRip — how every JSON answer is serialised.
#include "server/json_body.hpp"

#include <nlohmann/json.hpp>

namespace simrip {

Response JsonResponse(int status, const nlohmann::json& body) {
  Response response;
  response.status = status;
  response.content_type = "application/json";
  response.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return response;
}

}  // namespace simrip
