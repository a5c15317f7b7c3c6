// SimRip — errors at the HTTP boundary: QueryError codes to statuses, and the JSON error body.
#include "server/errors.hpp"

#include <nlohmann/json.hpp>

#include "server/json_body.hpp"

namespace simrip {

int HttpStatus(QueryError::Code code) {
  switch (code) {
    case QueryError::Code::kBadRequest: return 400;
    case QueryError::Code::kUnknownObject: return 404;
    case QueryError::Code::kUnknownEpisode: return 404;
    case QueryError::Code::kNotYetSeen: return 404;
    case QueryError::Code::kBeforeHistory: return 416;
    case QueryError::Code::kAfterLatest: return 416;
    case QueryError::Code::kInternal: return 500;
  }
  return 500;
}

std::string_view ErrorCodeName(QueryError::Code code) {
  switch (code) {
    case QueryError::Code::kBadRequest: return "bad_request";
    case QueryError::Code::kUnknownObject: return "unknown_object";
    case QueryError::Code::kUnknownEpisode: return "unknown_episode";
    case QueryError::Code::kNotYetSeen: return "not_yet_seen";
    case QueryError::Code::kBeforeHistory: return "before_history";
    case QueryError::Code::kAfterLatest: return "after_latest";
    case QueryError::Code::kInternal: return "internal";
  }
  return "internal";
}

Response ErrorResponse(int status, std::string_view code, std::string_view message) {
  return JsonResponse(status, {{"error", {{"code", code}, {"message", message}}}});
}

Response ErrorResponse(const QueryError& error) {
  return ErrorResponse(HttpStatus(error.code), ErrorCodeName(error.code), error.message);
}

}  // namespace simrip
