// SimRip — the query string of a request target: percent-decoding, parameters, strict numbers.
#include "server/query_string.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace simrip {
namespace {

//! Client input echoed in a message is cut short, so a 1 MiB value makes a short error.
std::string Echo(std::string_view text) {
  constexpr std::size_t kMaxEcho = 40;
  if (text.size() <= kMaxEcho) return std::string(text);
  return std::string(text.substr(0, kMaxEcho)) + "...";
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

//! from_chars over the whole text; `hint` ends the message and says what to send instead.
QueryResult<double> ParseNumber(std::string_view name, std::string_view text,
                                std::string_view hint) {
  std::string shown = std::string(name) + "=" + Echo(text);
  const char* reason = nullptr;
  double value = 0.0;
  if (text.empty()) {
    shown = name;
    reason = " is empty";
  } else {
    const char* last = text.data() + text.size();
    auto [end, error] = std::from_chars(text.data(), last, value, std::chars_format::general);
    if (error == std::errc::result_out_of_range) {
      reason = " is out of the range of a double";
    } else if (error != std::errc() || end != last) {
      reason = " is not a decimal number (no hex, no units, no spaces)";
    } else if (!std::isfinite(value)) {
      reason = " is not a finite number";
    }
  }
  if (reason != nullptr) {
    return std::unexpected(BadRequestError(shown + reason + "; " + std::string(hint)));
  }
  return value;
}

}  // namespace

std::optional<std::string> PercentDecode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out.push_back(text[i]);
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int high = HexValue(text[i + 1]);
    const int low = HexValue(text[i + 2]);
    if (high < 0 || low < 0) return std::nullopt;
    out.push_back(static_cast<char>(high * 16 + low));
    i += 2;
  }
  return out;
}

QueryResult<QueryParams> QueryParams::Parse(std::string_view query) {
  QueryParams result;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view piece = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
    if (piece.empty()) continue;
    const std::size_t eq = piece.find('=');
    const std::string_view raw_name = piece.substr(0, eq);
    const std::string_view raw_value =
        eq == std::string_view::npos ? std::string_view() : piece.substr(eq + 1);
    auto name = PercentDecode(raw_name);
    auto value = PercentDecode(raw_value);
    if (!name || !value) {
      return std::unexpected(BadRequestError("malformed percent-escape in '" + Echo(piece) +
                                        "'; escapes are % followed by two hex digits"));
    }
    if (result.Find(*name) != nullptr) {
      return std::unexpected(
          BadRequestError("parameter '" + Echo(*name) + "' is given more than once; give it once"));
    }
    result.params_.emplace_back(std::move(*name), std::move(*value));
  }
  return result;
}

const std::string* QueryParams::Find(std::string_view name) const {
  auto it = std::find_if(params_.begin(), params_.end(),
                         [name](const auto& param) { return param.first == name; });
  return it == params_.end() ? nullptr : &it->second;
}

std::optional<std::string> QueryParams::Take(std::string_view name) {
  auto it = std::find_if(params_.begin(), params_.end(),
                         [name](const auto& param) { return param.first == name; });
  if (it == params_.end()) return std::nullopt;
  std::string value = std::move(it->second);
  params_.erase(it);
  return value;
}

std::optional<std::string> QueryParams::FirstUnknown(
    std::span<const std::string_view> allowed) const {
  for (const auto& [name, value] : params_) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) return name;
  }
  return std::nullopt;
}

QueryResult<double> ParseDecimal(std::string_view name, std::string_view text) {
  return ParseNumber(name, text, "give a decimal number such as 12.5");
}

QueryResult<TimeSpec> ParseTime(const QueryParams& params, std::string_view name) {
  const std::string* text = params.Find(name);
  if (text == nullptr || *text == "latest") return TimeSpec::Latest();
  const std::string hint = "give seconds since the episode start, e.g. " + std::string(name) +
                           "=12.5, or " + std::string(name) + "=latest";
  auto seconds = ParseNumber(name, *text, hint);
  if (!seconds) return std::unexpected(seconds.error());
  return TimeSpec::At(*seconds);
}

QueryResult<TimeRange> ParseTimeRange(const QueryParams& params) {
  QueryResult<TimeSpec> from = TimeSpec::At(0.0);
  if (params.Find("from") != nullptr) from = ParseTime(params, "from");
  if (!from) return std::unexpected(from.error());
  const QueryResult<TimeSpec> to = ParseTime(params, "to");
  if (!to) return std::unexpected(to.error());
  return TimeRange{*from, *to};
}

}  // namespace simrip
