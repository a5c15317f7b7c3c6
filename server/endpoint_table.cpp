// SimRip — the endpoint table: declaring endpoints and matching a path to one.
#include "server/endpoint_table.hpp"

#include <stdexcept>

namespace simrip {
namespace {

//! "/a/b" -> {"a","b"}; a segment with a bad escape stays raw, so it matches no fixed segment
//! and fails object-id parsing.
std::vector<std::string> DecodedSegments(std::string_view path) {
  std::vector<std::string> out;
  path.remove_prefix(1);
  while (true) {
    const std::size_t slash = path.find('/');
    const std::string_view raw = path.substr(0, slash);
    out.push_back(PercentDecode(raw).value_or(std::string(raw)));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return out;
}

//! The declared path's segments, each "{name}" or a fixed text.
std::vector<std::string> PatternSegments(std::string_view path) {
  std::vector<std::string> out;
  path.remove_prefix(1);
  while (true) {
    const std::size_t slash = path.find('/');
    out.emplace_back(path.substr(0, slash));
    if (slash == std::string_view::npos) return out;
    path.remove_prefix(slash + 1);
  }
}

bool IsCapture(std::string_view segment) { return segment.starts_with('{'); }

//! Whether `decoded` fits the pattern `fixed`, with the captured segment in `segment`.
bool Fits(const std::vector<std::string>& fixed, const std::vector<std::string>& decoded, std::string& segment) {
  if (fixed.size() != decoded.size()) return false;
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    if (IsCapture(fixed[i])) {
      segment = decoded[i];
    } else if (fixed[i] != decoded[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

void EndpointTable::Add(Endpoint endpoint) {
  if (!endpoint.path.starts_with('/')) throw std::invalid_argument("endpoint path '" + endpoint.path + "' must start with /");
  if (endpoint.method != "GET" && endpoint.method != "POST") {
    throw std::invalid_argument(endpoint.path + ": method " + endpoint.method + " is neither GET nor POST");
  }
  if (!endpoint.answer) throw std::invalid_argument(endpoint.path + " has no answer");
  for (const Endpoint& known : endpoints_) {
    if (known.path == endpoint.path) throw std::invalid_argument(endpoint.path + " is declared twice");
  }
  patterns_.push_back(PatternSegments(endpoint.path));
  endpoints_.push_back(std::move(endpoint));
}

std::optional<EndpointMatch> EndpointTable::Match(std::string_view path) const {
  if (path.empty() || path.front() != '/') return std::nullopt;
  const std::vector<std::string> decoded = DecodedSegments(path);
  for (std::size_t i = 0; i < endpoints_.size(); ++i) {
    std::string segment;
    if (Fits(patterns_[i], decoded, segment)) return EndpointMatch{&endpoints_[i], std::move(segment)};
  }
  return std::nullopt;
}

std::vector<std::string_view> ParamsOf(const Endpoint& endpoint) {
  std::vector<std::string_view> names(endpoint.params.begin(), endpoint.params.end());
  if (endpoint.scope == EndpointScope::kEpisode) names.push_back("episode");
  return names;
}

}  // namespace simrip
