#include "query/episode_clock.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace simrip {
std::string FormatSeconds(double t) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2f", t);
  return text;
}

QueryResult<Tick> EpisodeClock::Resolve(TimeSpec t, Tick latest) const {
  if (latest < 0) {
    return std::unexpected(QueryError{QueryError::Code::kAfterLatest,
                                      "the episode has no committed tick yet; ask again in a moment"});
  }
  if (t.latest) return latest;
  if (!std::isfinite(t.seconds)) {
    return std::unexpected(QueryError{QueryError::Code::kBadRequest, "time must be a finite number of seconds"});
  }
  if (t.seconds < 0.0) {
    return std::unexpected(QueryError{QueryError::Code::kBeforeHistory,
                                      "t=" + FormatSeconds(t.seconds) + " is before the episode, which starts at t=0.00"});
  }
  const double end = SecondsOf(latest);
  const double ticks = std::floor((t.seconds + 1e-9) / dt_seconds_);
  if (ticks > static_cast<double>(latest)) {
    return std::unexpected(QueryError{QueryError::Code::kAfterLatest, "the episode ends at t=" + FormatSeconds(end) +
                                                                          "; use t<=" + FormatSeconds(end) + " or t=latest"});
  }
  return static_cast<Tick>(ticks);
}

Tick EpisodeClock::StepTicks(double seconds) const {
  // Saturated far below the tick range, so a huge step is one sample, never an overflow.
  constexpr double kMaxTicks = 1e15;
  return std::max<Tick>(1, static_cast<Tick>(std::llround(std::min(seconds / dt_seconds_, kMaxTicks))));
}

}  // namespace simrip
