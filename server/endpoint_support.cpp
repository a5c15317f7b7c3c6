// SimRip — what every endpoint's answering code shares.
#include "server/endpoint_support.hpp"

#include <algorithm>

#include <cctype>

namespace simrip {
namespace {

//! Compares in time independent of where the strings first differ, so the token cannot be
//! guessed a character at a time from response times.
bool SameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;  // the length is no secret worth hiding
  unsigned char differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ |= static_cast<unsigned char>(a[i] ^ b[i]);
  return differ == 0;
}

}  // namespace

bool HasToken(const Request& request, const std::string& token) {
  if (token.empty()) return true;
  constexpr std::string_view kScheme = "Bearer ";
  const std::string_view header = request.authorization;
  if (header.size() < kScheme.size()) return false;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(header[i])) != std::tolower(static_cast<unsigned char>(kScheme[i]))) return false;
  }
  return SameSecret(header.substr(kScheme.size()), token);
}

Response Unauthorized(std::string_view what) {
  Response response = ErrorResponse(401, "unauthorized",
                                    std::string(what) + " needs the server's token: send 'Authorization: Bearer TOKEN'");
  response.headers.emplace_back("WWW-Authenticate", "Bearer");
  return response;
}

std::string JoinedNames(std::span<const std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

std::optional<std::string> UnknownField(const nlohmann::json& object, std::span<const std::string_view> allowed) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) return key;
  }
  return std::nullopt;
}

std::optional<Vec3> JsonVec3(const nlohmann::json& value) {
  if (!value.is_array() || value.size() != 3) return std::nullopt;
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!value[i].is_number()) return std::nullopt;
    v[i] = value[i].get<double>();
  }
  return v;
}

Response BadRequest(std::string_view message) { return ErrorResponse(400, "bad_request", message); }

std::optional<Response> CheckParams(const QueryParams& params, std::string_view what,
                                    std::span<const std::string_view> allowed) {
  const std::optional<std::string> unknown = params.FirstUnknown(allowed);
  if (!unknown) return std::nullopt;
  const std::string takes = JoinedNames(allowed);
  return BadRequest("unknown parameter '" + unknown->substr(0, 40) + "' for " + std::string(what) +
                    "; it takes " + (takes.empty() ? std::string("no parameters") : takes));
}

QueryResult<double> ParseStep(const QueryParams& params, double fallback) {
  const std::string* text = params.Find("step");
  if (text == nullptr) return fallback;
  const QueryResult<double> step = ParseDecimal("step", *text);
  if (!step) return step;
  if (*step <= 0.0 || *step > kMaxStepSeconds) {
    return std::unexpected(QueryError{QueryError::Code::kBadRequest,
                                      "step=" + text->substr(0, 40) + " must be greater than 0 and at most " +
                                          std::to_string(static_cast<long>(kMaxStepSeconds)) +
                                          " seconds; give seconds between samples, e.g. step=0.1"});
  }
  return step;
}

QueryResult<ObjectId> ParseId(const std::string& text) {
  const std::optional<ObjectId> id = ParseObjectId(text);
  if (!id || FormatObjectId(*id) != text) {
    // Appended, not "'" + text: GCC 12 warns falsely (-Wrestrict) on a literal plus a string.
    std::string message(1, '\'');
    message += text.substr(0, 40);
    message += "' is not an object id; ids look like o7 (see /v1/objects)";
    return std::unexpected(QueryError{QueryError::Code::kUnknownObject, std::move(message)});
  }
  return *id;
}

}  // namespace simrip
