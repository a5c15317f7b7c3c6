// SimRip — the query string of a request target: percent-decoding, parameters, strict numbers.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "query/query_service.hpp"

namespace simrip {

//! Percent-decodes `text` per RFC 3986 ('+' stays '+', so "1e+5" survives unencoded);
//! nullopt on a malformed escape such as "%4" or "%zz".
std::optional<std::string> PercentDecode(std::string_view text);

//! The decoded parameters of a query string, each name given at most once.
class QueryParams {
 public:
  //! Parses "a=1&b=2" (no leading '?'); a repeated name or a bad escape is a kBadRequest whose
  //! message names it. "a" alone means an empty value; empty pieces ("a=1&&b=2") are skipped.
  static QueryResult<QueryParams> Parse(std::string_view query);

  //! The decoded value of `name`, or nullptr when absent.
  const std::string* Find(std::string_view name) const;

  //! Removes `name` and answers its value (nullopt when absent): for a parameter the dispatcher
  //! consumes before the endpoint sees the rest.
  std::optional<std::string> Take(std::string_view name);

  //! The first parameter whose name is not in `allowed`, so typos are not silently ignored.
  std::optional<std::string> FirstUnknown(std::span<const std::string_view> allowed) const;

 private:
  std::vector<std::pair<std::string, std::string>> params_;
};

//! Parses a whole string as a finite decimal number (std::from_chars, no hex, no whitespace,
//! no trailing characters). The kBadRequest message names the parameter and the bad value.
QueryResult<double> ParseDecimal(std::string_view name, std::string_view text);

//! The time parameter `name`: absent or "latest" is the latest tick, else a finite decimal.
//! Negative and huge values pass through: the service answers before_history / after_latest.
QueryResult<TimeSpec> ParseTime(const QueryParams& params, std::string_view name);

//! from..to as tracks, replays and events take them.
struct TimeRange {
  TimeSpec from;
  TimeSpec to;
};

//! `from` (absent: the episode's start) and `to` (absent: latest), each as ParseTime reads it.
QueryResult<TimeRange> ParseTimeRange(const QueryParams& params);

}  // namespace simrip
