// SimRip — GET /v1/world, /v1/objects, /v1/objects/{id} and /v1/objects/{id}/track.
#include "server/endpoint_world.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"

namespace simrip {
namespace {

//! The number of samples the service would return, counting only the recorded part of
//! [from, to]: requests reaching outside history are left to the service to refuse.
double SampleCount(double from, double to, double t_latest, double step) {
  const double low = std::max(from, 0.0);
  const double high = std::min(to, t_latest);
  if (high < low) return 0.0;
  // A small tolerance so that 0..1 step 0.1 counts 11 despite rounding in (high-low)/step.
  return std::floor((high - low) / step + 1e-9) + 1.0;
}

}  // namespace

Response WorldEndpoint(const QueryService& service, const QueryParams& params, bool objects_only) {
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  return Answer(service.WorldAt(*t), objects_only ? ObjectsJson : WorldJson);
}

Response ObjectEndpoint(const QueryService& service, const QueryParams& params, const std::string& id) {
  const QueryResult<ObjectId> object = ParseId(id);
  if (!object) return ErrorResponse(object.error());
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  return Answer(service.ObjectAt(*object, *t), ObjectAtTimeJson);
}

Response TrackEndpoint(const QueryService& service, const QueryParams& params, const std::string& id) {
  const QueryResult<ObjectId> object = ParseId(id);
  if (!object) return ErrorResponse(object.error());
  const QueryResult<TimeRange> range = ParseTimeRange(params);
  if (!range) return ErrorResponse(range.error());
  const TimeSpec from = range->from, to = range->to;
  const QueryResult<double> step = ParseStep(params, kDefaultTrackStep);
  if (!step) return ErrorResponse(step.error());
  const QueryResult<EpisodeStatus> episode = service.Status();
  if (!episode) return ErrorResponse(episode.error());
  if (episode->latest_tick < 0) {
    return ErrorResponse({QueryError::Code::kAfterLatest, "the episode has no committed tick yet; ask again in a moment"});
  }
  const double from_s = from.latest ? episode->t_latest : from.seconds;
  const double to_s = to.latest ? episode->t_latest : to.seconds;
  if (from_s > to_s) {
    return BadRequest("from (t=" + nlohmann::json(from_s).dump() + ") is after to (t=" +
                      nlohmann::json(to_s).dump() + "); give from <= to");
  }
  const double count = SampleCount(from_s, to_s, episode->t_latest, *step);
  if (count > static_cast<double>(kMaxTrackSamples)) {
    const std::string shown = count < 1e15 ? std::to_string(static_cast<long long>(count))
                                           : std::string("over 10^15");
    return BadRequest("this track would have " + shown + " samples, more than the limit of " +
                      std::to_string(kMaxTrackSamples) +
                      "; use a larger step or a shorter from..to range");
  }
  return Answer(service.Track(*object, from, to, *step),
                [&](const std::vector<TrackSample>& samples) {
                  return TrackJson(*object, samples);
                });
}

}  // namespace simrip
