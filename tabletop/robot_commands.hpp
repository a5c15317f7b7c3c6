// SimRip — the robot's mailbox for clients' commands (POST /v1/commands in `simrip demo`).
// A client thread posts a command and waits; the plant's side picks it up before a tick's
// steps, runs it as a procedure when the script leaves the robot idle, and hands what the
// robot did (acts) to the model's side with that tick; the model's side answers the client
// once that tick's input carries it, so the episode holds every act a client was told of.
// A stop is taken beside the command in hand and answered as soon as the plant's side has
// halted the robot. In lock-step the recording waits here while nothing runs. Every command
// taken up is logged with the tick it took effect in; a log read back replays the same way.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <expected>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "control/procedures.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "ports/command_sink.hpp"
#include "schema/episode_rows.hpp"
#include "tabletop/command_log.hpp"
#include "world/tick_input.hpp"

namespace simrip {

//! A client's command the robot finished, on its way to the model.
struct FinishedCommand {
  CommandOutcome outcome;       //!< all but `tick`, which the model's side fills in
  std::vector<RobotAct> acts;   //!< what it did to objects, for the tick's input
};

//! An object in the gripper, as a command grasped it.
struct HeldObject {
  ObjectId id = 0;
  Vec3 size{};
};

//! The procedure that carries `command` out; put places from `held`'s size.
std::unique_ptr<Procedure> MakeProcedure(Skills& skills, const RobotCommand& command,
                                         const std::optional<HeldObject>& held);

class RobotCommands final : public CommandSink {
 public:
  //! `lock_step`: the recording advances only while the robot acts (RecordingPlan::lock_step).
  explicit RobotCommands(bool lock_step = false) : lock_step_(lock_step) {}

  //! Any thread: one command at a time; a second while one is in hand is refused (robot_busy),
  //! but for a stop, which halts the one in hand.
  std::expected<CommandOutcome, CommandRefusal> Run(const RobotCommand& command) override;
  bool lock_step() const override { return lock_step_; }

  //! The plant's side, before the steps of `tick`: carries out a stop, then starts the waiting
  //! command or refuses it; in lock-step the command waits while the scene's script plays.
  void Drain(TabletopScenario& scenario, Tick tick);
  //! Before the recording starts: a log's commands, each taken up at its tick as a client's
  //! was when it was recorded (simrip record --replay).
  void Replay(std::vector<ScheduledCommand> schedule);
  //! Whether a command or a stop waits for the plant's side.
  bool Pending() const;
  //! Whether a client's command (not a stop) is posted and not yet answered.
  bool InHand() const;
  //! Whether a lock-step recording is waiting in AwaitPosted: time stands still until a command.
  bool Idle() const;
  //! The recording's side in lock-step: blocks until a command or a stop is posted (true), or
  //! the robot is closed or `stop` is set (false).
  bool AwaitPosted(const std::atomic<bool>& stop);
  //! The plant's side, after the tick's steps: the command that finished during them, if any.
  std::optional<FinishedCommand> TakeFinished();
  //! The plant's side, after the tick's steps: the log's rows that began or ended in them.
  std::vector<CommandRow> TakeLog() { return std::exchange(log_, {}); }
  //! The model's side: `finished` drives `tick`; its client hears the outcome.
  void Deliver(const FinishedCommand& finished, Tick tick);
  //! The robot stops for good: the command in hand and every later one are refused.
  void Close();

 private:
  using Answer = std::expected<CommandOutcome, CommandRefusal>;

  void Reply(Answer answer);
  std::expected<CommandOutcome, CommandRefusal> RunStop(std::unique_lock<std::mutex>& lock);
  //! Waits, holding `lock`, until `slot` holds an answer, and takes it.
  Answer TakeAnswer(std::unique_lock<std::mutex>& lock, std::optional<Answer>& slot);
  //! With the mutex held: a stop is posted and not yet carried out.
  bool StopWaits() const { return stop_requested_ && !stop_answer_; }
  //! Halts what the robot does and answers the stop's client, if a client asked.
  void CarryOutStop(TabletopScenario& scenario, Tick tick);
  //! Replay: the schedule's command or stop due at `tick`, as if a client had posted it.
  void TakeScheduled(Tick tick, std::optional<RobotCommand>& command, bool& stop);
  //! Checks `command`, logs it and starts it as a procedure, or refuses it.
  void Start(TabletopScenario& scenario, const RobotCommand& command, Tick tick);
  //! The log's row for `command`, taken up at `tick`, with the next seq.
  CommandRow NewRow(const RobotCommand& command, Tick tick);
  //! Logs `row`'s command as refused where it was taken up, and tells its client.
  void Refuse(CommandRow row, const CommandRefusal& refusal);
  //! Why the robot, as the plant's side knows it, cannot start `command`; nullopt if it can.
  std::optional<CommandRefusal> Check(const RobotCommand& command) const;
  void OnDone(TabletopScenario& scenario, const RobotCommand& command, double t_start, const RobotRecord& record);

  const bool lock_step_;
  mutable std::mutex mutex_;
  std::condition_variable answered_;
  std::condition_variable posted_;
  bool in_hand_ = false;                 //!< a client waits on a command
  std::optional<RobotCommand> waiting_;  //!< posted, not yet picked up by the plant's side
  std::optional<Answer> answer_;
  bool closed_ = false;
  bool stop_requested_ = false;             //!< a stop's client waits for the plant's side
  bool idle_ = false;                       //!< the recording waits in AwaitPosted
  std::optional<Answer> stop_answer_;

  // The plant's side only.
  std::optional<HeldObject> held_;
  std::optional<FinishedCommand> finished_;
  std::deque<ScheduledCommand> schedule_;  //!< replay: the log's commands not yet due
  Tick tick_ = 0;                          //!< the tick whose steps run now
  std::int64_t next_seq_ = 1;
  std::optional<CommandRow> running_;      //!< the log's row of the procedure that runs
  std::vector<CommandRow> log_;            //!< rows since the last TakeLog
};

}  // namespace simrip
