// SimRip — running a procedure's phases in order.
#include "control/procedure.hpp"

namespace simrip {

Procedure::Procedure(ArmController& controller, std::string name, std::vector<Phase> phases)
    : controller_(controller), name_(std::move(name)), phases_(std::move(phases)) {}

std::string Procedure::phase() const { return current_ < phases_.size() ? phases_[current_].name : "done"; }

void Procedure::Fail(const std::string& why) {
  outcome_ = ProcedureOutcome{ProcedureStatus::kFailed, name_ + ": " + phases_[current_].name + ": " + why, 0.0, 0.0};
  controller_.Hold();
}

void Procedure::Begin() {
  if (current_ == phases_.size()) {
    outcome_ = ProcedureOutcome{ProcedureStatus::kSucceeded, {}, reading_.first, reading_.second};
    return;
  }
  const std::string failure = phases_[current_].start ? phases_[current_].start() : std::string();
  if (!failure.empty()) return Fail(failure);
  begun_ = true;
  phase_time_ = 0.0;
}

ActuatorCommand Procedure::Tick(const Proprioception& sensed) {
  if (!outcome_ && !begun_) Begin();
  if (!outcome_) {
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
