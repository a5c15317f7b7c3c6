// SimRip — procedures as step-wise state machines. Each tick takes the sensed state and gives
// the actuator command; when done, an outcome says what happened or why it failed. A
// procedure is a list of phases run in order; a phase may fail the whole procedure.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/arm_controller.hpp"
#include "control/hand_watch.hpp"

namespace simrip {

enum class ProcedureStatus { kSucceeded, kFailed };

struct ProcedureOutcome {
  ProcedureStatus status = ProcedureStatus::kSucceeded;
  std::string reason;        //!< empty on success; else why, e.g. "out of reach: 0.12 m too far"
  double value = 0.0;        //!< the procedure's reading, if any (weigh: payload kg)
  double spread = 0.0;       //!< its standard deviation over the samples taken
  bool ok() const { return status == ProcedureStatus::kSucceeded; }
};

//! What a phase tells the procedure after a tick.
struct PhaseResult {
  enum Kind { kContinue, kNext, kFail } kind = kContinue;
  std::string reason;
  std::optional<std::pair<double, double>> reading;  //!< (value, spread) for the outcome
  static PhaseResult Continue() { return {}; }
  static PhaseResult Next() { return {kNext, {}, std::nullopt}; }
  static PhaseResult Fail(std::string why) { return {kFail, std::move(why), std::nullopt}; }
};

struct Phase {
  std::string name;
  //! Called once when the phase begins; a non-empty string fails the procedure.
  std::function<std::string()> start;
  //! Called each tick, with the seconds since the phase began.
  std::function<PhaseResult(const Proprioception&, double)> tick;
};

//! One phase that runs `tries` in turn: the phases of the first, and if one of them fails, the
//! phases of the next from its first, and so on. It succeeds with the first try whose phases
//! all succeed, and fails with the last one's failure ("try 2 of 2: descend: ...").
Phase Attempts(std::string name, std::vector<std::vector<Phase>> tries);

class Procedure {
 public:
  //! `closing` runs after `phases`, whether they succeeded or failed (a look at where the robot
  //! acted); it cannot change the outcome, which is set once it is over.
  Procedure(ArmController& controller, std::string name, std::vector<Phase> phases, std::vector<Phase> closing = {});

  //! Makes the procedure wait while `watch` has the user's hand in the arm's way: the arm
  //! stops where it is, the phase's time stands still, and it goes on once the way is clear.
  //! A hand in the way for `max_wait` seconds at a stretch fails it. Null: it never waits.
  void WatchForHand(const HandWatch* watch, double max_wait);

  //! One 5 ms tick. After the outcome is set, the controller simply holds.
  ActuatorCommand Tick(const Proprioception& sensed);

  const std::optional<ProcedureOutcome>& outcome() const { return outcome_; }
  bool done() const { return outcome_.has_value(); }
  const std::string& name() const { return name_; }
  //! The phase running now, for logs.
  std::string phase() const;

 private:
  void Begin();
  void Fail(const std::string& why);
  //! The phases have ended in `result`: the closing phases run next, or the procedure is done.
  void Conclude(ProcedureOutcome result);
  //! This tick's check of the hand: true while the procedure waits (it may fail doing so).
  bool WaitForHand();

  ArmController& controller_;
  std::string name_;
  std::vector<Phase> phases_;
  std::vector<Phase> closing_;
  std::optional<ProcedureOutcome> result_;  //!< while the closing phases run
  std::size_t current_ = 0;
  bool begun_ = false;
  double phase_time_ = 0.0;
  std::pair<double, double> reading_{0.0, 0.0};
  std::optional<ProcedureOutcome> outcome_;
  const HandWatch* hand_watch_ = nullptr;
  double max_hand_wait_ = 0.0;
  double hand_wait_spell_ = 0.0;  //!< s of the wait going on now
};

}  // namespace simrip
