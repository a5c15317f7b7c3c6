// SimRip — GET /v1/world/track.
#include "server/endpoint_world_track.hpp"

#include <array>
#include <cmath>

#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"

namespace simrip {
namespace {

constexpr double kDefaultStep = 0.1;

//! Seconds of a time parameter: `latest` is the episode's latest time.
double SecondsOf(TimeSpec t, const EpisodeStatus& episode) { return t.latest ? episode.t_latest : t.seconds; }

}  // namespace

Response WorldTrackEndpoint(const QueryService& service, const QueryParams& params) {
  const QueryResult<TimeRange> range = ParseTimeRange(params);
  if (!range) return ErrorResponse(range.error());
  const TimeSpec from = range->from, to = range->to;
  const QueryResult<double> parsed_step = ParseStep(params, kDefaultStep);
  if (!parsed_step) return ErrorResponse(parsed_step.error());
  const double step = *parsed_step;
  const QueryResult<EpisodeStatus> episode = service.Status();
  if (!episode) return ErrorResponse(episode.error());
  const double first = SecondsOf(from, *episode);
  const double last = SecondsOf(to, *episode);
  if (first > last) {
    return BadRequest("from (t=" + nlohmann::json(first).dump() + ") is after to (t=" + nlohmann::json(last).dump() +
                      "); give from <= to");
  }
  // A small tolerance so that 0..1 step 0.1 counts 11 despite rounding in (last-first)/step.
  const double count = std::floor((last - first) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxWorldSamples)) {
    return BadRequest("this replay would have more than " + std::to_string(kMaxWorldSamples) +
                      " whole-world samples; use a larger step or a shorter from..to range");
  }
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    // Each time from the start, not accumulated: errors in step do not add up.
    const QueryResult<WorldView> world = service.WorldAt(TimeSpec::At(first + static_cast<double>(i) * step));
    if (!world) return ErrorResponse(world.error());
    states.push_back(WorldJson(*world));
  }
  return JsonResponse(200, {{"from", first}, {"to", last}, {"step", step}, {"states", std::move(states)}});
}

}  // namespace simrip
