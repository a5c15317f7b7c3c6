// SimRip — the parameters of GET /v1/live.
#include "server/live_options.hpp"

#include <string>

#include "server/query_string.hpp"

namespace simrip {
namespace {


//! "a, b and c".
std::string Listed(std::span<const std::string_view> names) {
  std::string listed;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) listed += i + 1 == names.size() ? " and " : ", ";
    listed += names[i];
  }
  return listed;
}

}  // namespace

QueryResult<LiveOptions> ParseLiveOptions(std::string_view query, std::span<const std::string_view> allowed) {
  const auto bad = [](std::string message) {
    return std::unexpected(QueryError{QueryError::Code::kBadRequest, std::move(message)});
  };
  const QueryResult<QueryParams> params = QueryParams::Parse(query);
  if (!params) return std::unexpected(params.error());
  if (const auto unknown = params->FirstUnknown(allowed)) {
    return bad("GET /v1/live takes " + Listed(allowed) + ", not '" + *unknown + "'");
  }
  static_assert(kLiveMinRate == 0.1 && kLiveMaxRate == 50.0, "the message below spells them");
  LiveOptions options;
  if (const std::string* rate = params->Find("rate")) {
    const QueryResult<double> value = ParseDecimal("rate", *rate);
    if (!value) return std::unexpected(value.error());
    if (!(*value >= kLiveMinRate && *value <= kLiveMaxRate)) {
      return bad("rate=" + *rate + " is out of range; use 0.1 to 50 states per second");
    }
    options.rate = *value;
  }
  if (const std::string* flag = params->Find("objects_only")) {
    if (*flag != "" && *flag != "true" && *flag != "false") {
      return bad("objects_only='" + *flag + "' must be true or false");
    }
    options.objects_only = *flag != "false";
  }
  if (const std::string* episode = params->Find("episode")) options.episode = *episode;
  return options;
}

}  // namespace simrip
