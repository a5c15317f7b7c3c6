// SimRip — what every endpoint's answering code shares: refusing unknown parameters, parsing
// object ids and times, and turning a query result into a response.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "query/query_service.hpp"
#include "server/errors.hpp"
#include "server/http_message.hpp"
#include "server/json_body.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! "a, b, c": names as messages list them.
std::string JoinedNames(std::span<const std::string_view> names);

//! The first key of a JSON object not in `allowed`, so a misspelt field is refused, not ignored.
std::optional<std::string> UnknownField(const nlohmann::json& object, std::span<const std::string_view> allowed);

//! A JSON [x, y, z] of three numbers; nullopt for anything else.
std::optional<Vec3> JsonVec3(const nlohmann::json& value);

//! A 400 bad_request with `message`.
Response BadRequest(std::string_view message);

//! True when `token` is empty or the request carries "Authorization: Bearer TOKEN" (the
//! scheme in any case). Compares in time independent of where the strings differ.
bool HasToken(const Request& request, const std::string& token);

//! The 401 unauthorized a write endpoint (`what`: "POST /v1/frames") answers without the token.
Response Unauthorized(std::string_view what);

//! Refuses a parameter not in `allowed`, naming what `what` ("GET /v1/events") takes, so a
//! typo ("tt=5") does not silently mean "latest".
std::optional<Response> CheckParams(const QueryParams& params, std::string_view what,
                                    std::span<const std::string_view> allowed);

//! Object ids are canonical "o7": "o07" would name the same object twice, so it is refused
//! (unknown_object, with a hint).
QueryResult<ObjectId> ParseId(const std::string& text);

//! Sample steps longer than this (11.6 days) are refused: past it, step/dt leaves a tick's range.
inline constexpr double kMaxStepSeconds = 1e6;

//! The `step` parameter: absent is `fallback`; else a decimal in (0, kMaxStepSeconds].
QueryResult<double> ParseStep(const QueryParams& params, double fallback);

//! A successful result encoded as a 200 JSON body, or its error.
template <typename T, typename Encode>
Response Answer(const QueryResult<T>& result, Encode encode) {
  if (!result) return ErrorResponse(result.error());
  return JsonResponse(200, encode(*result));
}

}  // namespace simrip
