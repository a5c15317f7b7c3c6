// SimRip — running a procedure's phases in order.
#include "control/procedure.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace simrip {
namespace {

//! m: a way ahead this short is an arm at rest or settling, not a move.
constexpr double kStillWay = 0.005;

}  // namespace

Phase Attempts(std::string name, std::vector<std::vector<Phase>> tries) {
  struct Progress {
    std::vector<std::vector<Phase>> tries;
    std::size_t attempt = 0;
    std::size_t phase = 0;
    double began = 0.0;  //!< the outer phase's seconds when the inner one began
  };
  auto at = std::make_shared<Progress>(Progress{std::move(tries)});
  const auto last_failure = [at](const std::string& phase, const std::string& why) {
    return "try " + std::to_string(at->attempt + 1) + " of " + std::to_string(at->tries.size()) + ": " + phase + ": " + why;
  };
  // Starts the inner phase `at` points to, moving on to the next try while one fails to start.
  auto begin = [at, last_failure](double now) -> std::string {
    for (;;) {
      const Phase& inner = at->tries[at->attempt][at->phase];
      std::string failure = inner.start ? inner.start() : std::string();
      at->began = now;
      if (failure.empty()) return {};
      if (at->attempt + 1 == at->tries.size()) return last_failure(inner.name, failure);
      ++at->attempt;
      at->phase = 0;
    }
  };
  return {std::move(name),
          [at, begin] {
            at->attempt = at->phase = 0;
            return begin(0.0);
          },
          [at, begin, last_failure](const Proprioception& sensed, double t) {
            const Phase& inner = at->tries[at->attempt][at->phase];
            PhaseResult r = inner.tick(sensed, t - at->began);
            if (r.kind == PhaseResult::kContinue) return r;
            if (r.kind == PhaseResult::kNext) {
              if (++at->phase == at->tries[at->attempt].size()) return r;
            } else {
              if (at->attempt + 1 == at->tries.size()) return PhaseResult::Fail(last_failure(inner.name, r.reason));
              ++at->attempt;
              at->phase = 0;
            }
            const std::string failure = begin(t);
            return failure.empty() ? PhaseResult::Continue() : PhaseResult::Fail(failure);
          }};
}

Procedure::Procedure(ArmController& controller, std::string name, std::vector<Phase> phases, std::vector<Phase> closing)
    : controller_(controller), name_(std::move(name)), phases_(std::move(phases)), closing_(std::move(closing)) {}

std::string Procedure::phase() const { return current_ < phases_.size() ? phases_[current_].name : "done"; }

void Procedure::Fail(const std::string& why) {
  controller_.Hold();
  if (result_) return Conclude(*result_);  // a closing phase that fails ends the closing
  Conclude({ProcedureStatus::kFailed, name_ + ": " + phases_[current_].name + ": " + why, 0.0, 0.0});
}

void Procedure::Conclude(ProcedureOutcome result) {
  if (result_ || closing_.empty()) {
    outcome_ = std::move(result);
    return;
  }
  result_ = std::move(result);
  phases_ = std::move(closing_);
  current_ = 0;
  begun_ = false;
}

void Procedure::Begin() {
  if (current_ == phases_.size()) {
    Conclude(result_.value_or(ProcedureOutcome{ProcedureStatus::kSucceeded, {}, reading_.first, reading_.second}));
    return;
  }
  const std::string failure = phases_[current_].start ? phases_[current_].start() : std::string();
  if (!failure.empty()) return Fail(failure);
  begun_ = true;
  phase_time_ = 0.0;
}

void Procedure::WatchForHand(const HandWatch* watch, double max_wait) {
  hand_watch_ = watch;
  max_hand_wait_ = max_wait;
}

bool Procedure::WaitForHand() {
  bool blocked = false;
  if (hand_watch_ != nullptr) {
    const auto [from, to] = controller_.WayAhead();
    // An arm at rest (a squeeze, a weighing's samples) strikes nothing: only a move waits.
    blocked = (to - from).norm() > kStillWay && hand_watch_->InTheWay(from, to);
  }
  controller_.Pause(blocked);
  if (!blocked) {
    hand_wait_spell_ = 0.0;
    return false;
  }
  hand_wait_spell_ += kControlPeriodSeconds;
  if (hand_wait_spell_ >= max_hand_wait_) {
    controller_.Pause(false);
    Fail("the user's hand stayed in the way for " + std::to_string(std::lround(max_hand_wait_)) + " s");
  }
  return true;
}

ActuatorCommand Procedure::Tick(const Proprioception& sensed) {
  while (!outcome_ && !begun_) Begin();  // a phase that fails to start leads to the closing ones
  if (!outcome_ && !WaitForHand()) {
    const PhaseResult r = phases_[current_].tick(sensed, phase_time_);
    phase_time_ += kControlPeriodSeconds;
    if (r.reading) reading_ = *r.reading;
    if (r.kind == PhaseResult::kFail) {
      Fail(r.reason);
    } else if (r.kind == PhaseResult::kNext) {
      ++current_;
      begun_ = false;
      if (current_ == phases_.size()) Begin();
    }
  }
  return controller_.Tick(sensed);
}

}  // namespace simrip
