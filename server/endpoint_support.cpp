// SimRip — what every endpoint's answering code shares.
#include "server/endpoint_support.hpp"

namespace simrip {

Response BadRequest(std::string_view message) { return ErrorResponse(400, "bad_request", message); }

std::optional<Response> CheckParams(const QueryParams& params, std::string_view what,
                                    std::span<const std::string_view> allowed) {
  const std::optional<std::string> unknown = params.FirstUnknown(allowed);
  if (!unknown) return std::nullopt;
  std::string takes;
  for (std::string_view name : allowed) takes += (takes.empty() ? "" : ", ") + std::string(name);
  return BadRequest("unknown parameter '" + unknown->substr(0, 40) + "' for " + std::string(what) +
                    "; it takes " + (takes.empty() ? std::string("no parameters") : takes));
}

QueryResult<ObjectId> ParseId(const std::string& text) {
  const std::optional<ObjectId> id = ParseObjectId(text);
  if (!id || FormatObjectId(*id) != text) {
    return std::unexpected(QueryError{
        QueryError::Code::kUnknownObject,
        "'" + text.substr(0, 40) + "' is not an object id; ids look like o7 (see /v1/objects)"});
  }
  return *id;
}

}  // namespace simrip
