// SimRip — the metadata every new episode starts with.
#include "recorder/episode_meta.hpp"

#include <cstdio>
#include <ctime>
#include <random>

#include "world/codec.hpp"

namespace simrip {
namespace {

std::string UtcStamp(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}

//! Eight hex digits from the system's entropy: two recordings of one scenario and seed in the
//! same second still get distinct ids, so a library can serve both.
std::string RandomSuffix() {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", std::random_device()());
  return text;
}

}  // namespace

EpisodeMeta NewEpisodeMeta(const std::string& scenario, std::uint64_t seed, const WorldModel& model,
                           const RecorderOptions& options) {
  EpisodeMeta meta;
  meta.episode_id = scenario;
  meta.episode_id.append("-s").append(std::to_string(seed)).append("-").append(UtcStamp("%Y%m%dT%H%M%SZ"));
  meta.episode_id.append("-").append(RandomSuffix());
  meta.scenario = scenario;
  meta.seed = seed;
  meta.software_version = SIMRIP_VERSION;
  meta.started_at = UtcStamp("%Y-%m-%dT%H:%M:%SZ");
  meta.dt_ns = model.dt.count();
  meta.keyframe_period = options.keyframe_period;
  meta.track_period = options.track_period;
  meta.model = EncodeModel(model);
  return meta;
}

}  // namespace simrip
