// SimRip — the parameters of GET /v1/live.
#include "server/live_options.hpp"

#include <array>
#include <string>

#include "server/query_string.hpp"

namespace simrip {

QueryResult<LiveOptions> ParseLiveOptions(std::string_view query) {
  const auto bad = [](std::string message) {
    return std::unexpected(QueryError{QueryError::Code::kBadRequest, std::move(message)});
  };
  const QueryResult<QueryParams> params = QueryParams::Parse(query);
  if (!params) return std::unexpected(params.error());
  static constexpr std::array<std::string_view, 3> kAllowed{"rate", "objects_only", "episode"};
  if (const auto unknown = params->FirstUnknown(kAllowed)) {
    return bad("GET /v1/live takes rate, objects_only and episode, not '" + *unknown + "'");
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
