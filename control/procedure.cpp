// SimRip — running a procedure's phases in order.
#include "control/procedure.hpp"

namespace simrip {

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

ActuatorCommand Procedure::Tick(const Proprioception& sensed) {
  while (!outcome_ && !begun_) Begin();  // a phase that fails to start leads to the closing ones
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
