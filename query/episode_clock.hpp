// SimRip — from the API's seconds to the store's ticks, with the reasons a time can't be used.
#pragma once

#include <chrono>
#include <string>

#include "query/query_service.hpp"

namespace simrip {

//! Seconds as the API's messages print them: two decimals.
std::string FormatSeconds(double t);

//! Times map to the last tick at or before them: the state at t is the state of tick
//! floor(t/dt), with a nanosecond of slack so decimal times like 0.07 land on their tick.
class EpisodeClock {
 public:
  explicit EpisodeClock(std::chrono::nanoseconds dt) : dt_(dt), dt_seconds_(std::chrono::duration<double>(dt).count()) {}

  //! Integer nanoseconds divided once: the double nearest the tick's decimal time (0.7, not
  //! 0.7000000000000001 as tick * 0.01 gives).
  double SecondsOf(Tick tick) const { return static_cast<double>(tick * dt_.count()) / 1e9; }
  //! The tick answering `t` in an episode whose latest committed tick is `latest`.
  QueryResult<Tick> Resolve(TimeSpec t, Tick latest) const;
  //! A duration as a whole number of ticks, at least one.
  Tick StepTicks(double seconds) const;

 private:
  std::chrono::nanoseconds dt_;
  double dt_seconds_;
};

}  // namespace simrip
