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
#include <utility>
#include <vector>

#include "control/hand_watch.hpp"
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
  bool scripted = false;        //!< the scene's robot action (no client waits on it), refused ones too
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
  //! The model's side: the scene's robot action `command`, joining the script's queue at `tick`
  //! (which the plant has not produced yet); it starts once the robot is free, as a client's
  //! command would, and its end comes back marked scripted.
  void PostScripted(Tick tick, const RobotCommand& command);
  //! The model's side: what a frame showed of the user's hand, for the robot's hand watch
  //! from `tick` on (a tick the plant has not produced yet, as PostScripted's).
  void SeeHand(Tick tick, HandNews news);
  //! The model's side: whether the scene's robot script still plays; in lock-step clients'
  //! commands wait for it as for the user's script.
  void SetScriptPlaying(bool playing) { script_playing_ = playing; }
  //! Whether a command log is being replayed: the scene's robot script is in it already.
  bool replaying() const { return replaying_; }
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
  //! The plant's side, after the tick's steps: the object grasped or let go during them while
  //! a command still runs. The model holds it from the moment the fingers close on it (a
  //! weighing lifts it off its place long before it ends, and the table seen bare there had
  //! it judged gone), and lets go of it where the fingers opened, not where the look that ends
  //! a put or a release takes the hand.
  std::vector<RobotAct> TakeGripChanges(const TabletopScenario& scenario);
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
  //! A command of the schedule due at `tick` (a replay's, the scene's robot action): a stop
  //! halts the robot, a logged refusal is refused again, a client's becomes `command` as if
  //! posted now, the scene's joins the script's queue.
  void TakeScheduled(TabletopScenario& scenario, ScheduledCommand& due, Tick tick, std::optional<RobotCommand>& command);
  //! Checks `command`, logs it and starts it as a procedure, or refuses it.
  void Start(TabletopScenario& scenario, const RobotCommand& command, Tick tick, bool scripted);
  //! The log's row for `command`, taken up at `tick`, with the next seq.
  CommandRow NewRow(const RobotCommand& command, Tick tick, bool scripted);
  //! Logs `row`'s command as refused where it was taken up, and tells its client (or, for the
  //! scene's robot action, the model's side, which waits for its end).
  void Refuse(CommandRow row, const CommandRefusal& refusal, bool scripted);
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
  std::deque<ScheduledCommand> schedule_;   //!< a replay's commands, the scene's robot actions: not yet due
  std::deque<std::pair<Tick, HandNews>> hand_news_;  //!< SeeHand's, not yet due
  std::atomic<bool> script_playing_{false};
  bool replaying_ = false;
  bool idle_ = false;                       //!< the recording waits in AwaitPosted
  std::optional<Answer> stop_answer_;

  // The plant's side only.
  std::optional<HeldObject> held_;
  std::optional<FinishedCommand> finished_;
  Tick tick_ = 0;                          //!< the tick whose steps run now
  std::int64_t next_seq_ = 1;
  std::optional<CommandRow> running_;      //!< the log's row of the procedure that runs
  ObjectId running_object_ = 0;            //!< what it acts on: its object, else the one held (0: none)
  std::optional<HeldObject> running_grasp_;  //!< what it grasps (grasp, weigh), once the fingers close
  bool running_scripted_ = false;          //!< that procedure is the scene's robot action
  std::deque<RobotCommand> script_queue_;  //!< the scene's robot actions due, waiting for the robot
  std::vector<CommandRow> log_;            //!< rows since the last TakeLog
};

}  // namespace simrip
