// SimRip — from the API's seconds to the store's ticks, with the reasons a time can't be used.
#pragma once

#include "query/query_service.hpp"

namespace simrip {

//! Times map to the last tick at or before them: the state at t is the state of tick
//! floor(t/dt), with a nanosecond of slack so decimal times like 0.07 land on their tick.
class EpisodeClock {
 public:
  explicit EpisodeClock(double dt) : dt_(dt) {}

  double SecondsOf(Tick tick) const { return static_cast<double>(tick) * dt_; }
  //! The tick answering `t` in an episode whose latest committed tick is `latest`.
  QueryResult<Tick> Resolve(TimeSpec t, Tick latest) const;
  //! A duration as a whole number of ticks, at least one.
  Tick StepTicks(double seconds) const;

 private:
  double dt_;
};

}  // namespace simrip
