// SimRip — the robot's mailbox: one client command at a time, from the posting thread through
// the plant's side to the model's.
#include "tabletop/robot_commands.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "tabletop/placement.hpp"

namespace simrip {
namespace {

const CommandRefusal kScriptBusy{409, "robot_busy",
                                 "the robot is running its scenario's own procedures; retry when it is idle"};

//! Skills' pace for each manner. At 1.6 every procedure still settles and succeeds, and weighing
//! at that pace (its strokes included) reads the masses as well as at 1.
double PaceOf(Manner manner) {
  switch (manner) {
    case Manner::kSlow: return 0.5;
    case Manner::kNormal: return 1.0;
    case Manner::kFast: return 1.6;
  }
  return 1.0;
}

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! The point a command aims at: its point, else its object's centre.
Eigen::Vector3d AimOf(const RobotCommand& command) {
  return ToEigen(command.point ? *command.point : command.object->centre);
}

Footprint FootprintOf(const CommandTarget& target) {
  return {{target.centre[0], target.centre[1]}, {target.size[0], target.size[1]}};
}

//! The command's nearby objects but the held one, as footprints.
std::vector<Footprint> AroundOf(const RobotCommand& command, const std::optional<HeldObject>& held) {
  std::vector<Footprint> around;
  for (const CommandTarget& other : command.nearby) {
    if (!held || other.id != held->id) around.push_back(FootprintOf(other));
  }
  return around;
}

//! Put's procedure: on the other's top, or at a place.
std::unique_ptr<Procedure> PutProcedure(Skills& skills, const RobotCommand& command,
                                        const std::optional<HeldObject>& held, double pace) {
  const double half = held ? held->size[2] / 2.0 : 0.0;
  if (command.placement == Placement::kOn) {
    const CommandTarget& other = *command.reference;
    return skills.Put({other.centre[0], other.centre[1], other.centre[2] + other.size[2] / 2.0 + half}, pace);
  }
  // No point: a placement Placed left as it was, holding nothing; the put fails so.
  const Eigen::Vector3d place = command.point ? ToEigen(*command.point) : ToEigen(command.reference->centre);
  return skills.Put(place + Eigen::Vector3d(0, 0, half), pace);
}

std::string Id(ObjectId id) { return FormatObjectId(id); }

//! The highest top among the objects the command names or has near, m above the table.
//! The objects the command names and those near them, but the held one, as the robot believes they stand.
std::vector<Standing> StandingOf(const RobotCommand& command, const std::optional<HeldObject>& held) {
  std::vector<Standing> standing;
  const auto add = [&](const CommandTarget& object) {
    if (!held || object.id != held->id) standing.push_back({FootprintOf(object), object.centre[2] + object.size[2] / 2.0});
  };
  for (const CommandTarget& object : command.nearby) add(object);
  for (const auto* named : {&command.object, &command.reference, &command.second_reference}) {
    if (*named) add(**named);
  }
  return standing;
}

//! One of `nearby` the model believes rests on `object`: its centre above the other's top and
//! over its footprint, where the fingers coming down would meet it first.
std::optional<ObjectId> LyingOn(const CommandTarget& object, const std::vector<CommandTarget>& nearby) {
  const double top = object.centre[2] + object.size[2] / 2.0;
  for (const CommandTarget& other : nearby) {
    const bool over = std::abs(other.centre[0] - object.centre[0]) < object.size[0] / 2.0 &&
                      std::abs(other.centre[1] - object.centre[1]) < object.size[1] / 2.0;
    if (over && other.centre[2] > top) return other.id;
  }
  return std::nullopt;
}

NamedOutline Named(const CommandTarget& target) {
  return {{{target.centre[0], target.centre[1]}, {target.size[0], target.size[1]}, target.round}, Id(target.id)};
}

//! A put beside, between, away from ... other objects, as a put at the spot PlacementSpot
//! finds where the robot can set what it holds down; on keeps its reference. Refused when no
//! spot will do. Holding nothing, the command stays as it is (its put fails, holding nothing).
std::expected<RobotCommand, CommandRefusal> Placed(RobotCommand command, const Skills& skills,
                                                   const std::optional<HeldObject>& held) {
  const bool relative = command.placement != Placement::kPlace;
  if (command.action != CommandAction::kPut || !relative || !skills.holding()) return command;
  const Holding& holding = *skills.holding();
  PlacementScene scene;
  const bool round = command.object && command.object->round;
  scene.held = {{holding.picked_at.head<2>(), holding.size.head<2>(), round},
                command.object ? Id(command.object->id) : std::string("what it holds")};
  scene.references.push_back(Named(*command.reference));
  if (command.second_reference) scene.references.push_back(Named(*command.second_reference));
  for (const CommandTarget& other : command.nearby) {
    if (!command.object || other.id != command.object->id) scene.around.push_back(Named(other));
  }
  scene.viewer = command.viewer ? Eigen::Vector2d(command.viewer->eye[0], command.viewer->eye[1])
                                : Eigen::Vector2d(skills.arm().base.head<2>());
  scene.viewer_name = command.viewer && command.viewer->user ? "the user" : "the robot";
  const std::expected<Eigen::Vector2d, std::string> spot = PlacementSpot(command.placement, scene, CheckOf(skills, StandingOf(command, held)));
  if (!spot) return std::unexpected(CommandRefusal{409, "cannot_place", spot.error()});
  if (command.placement == Placement::kOn) return command;
  command.placement = Placement::kPlace;
  command.point = Vec3{spot->x(), spot->y(), 0.0};
  return command;
}

}  // namespace

std::unique_ptr<Procedure> MakeProcedure(Skills& skills, const RobotCommand& command,
                                         const std::optional<HeldObject>& held) {
  const double pace = PaceOf(command.manner);
  skills.KnowSurroundings(StandingOf(command, held));
  switch (command.action) {
    case CommandAction::kTouch: {
      const CommandTarget& object = *command.object;
      return skills.Touch(ToEigen(object.centre) + Eigen::Vector3d(0, 0, object.size[2] / 2.0), pace);
    }
    case CommandAction::kLookAt: return skills.LookAt(AimOf(command), pace);
    case CommandAction::kPointAt: return skills.PointAt(AimOf(command), pace);
    case CommandAction::kGrasp:
      return skills.Grasp(ToEigen(command.object->centre), ToEigen(command.object->size), pace, AroundOf(command, held));
    case CommandAction::kWeigh:
      return skills.Weigh(ToEigen(command.object->centre), ToEigen(command.object->size), pace, AroundOf(command, held));
    case CommandAction::kLift: return skills.Lift(command.height, pace);
    case CommandAction::kPut: return PutProcedure(skills, command, held, pace);
    case CommandAction::kRelease: return skills.Release(pace);
    case CommandAction::kWait: return skills.Pause(command.seconds);
    case CommandAction::kStop: break;  // never a procedure: RobotCommands carries it out
  }
  return nullptr;
}

std::expected<CommandOutcome, CommandRefusal> RobotCommands::Run(const RobotCommand& command) {
  std::unique_lock lock(mutex_);
  if (closed_) return std::unexpected(CommandRefusal{409, "robot_stopped", "the robot has stopped: the recording ended"});
  if (command.action == CommandAction::kStop) return RunStop(lock);
  if (in_hand_) {
    return std::unexpected(CommandRefusal{409, "robot_busy",
                                          "the robot is carrying out another command; retry when it has answered"});
  }
  in_hand_ = true;
  waiting_ = command;
  posted_.notify_all();
  Answer answer = TakeAnswer(lock, answer_);
  in_hand_ = false;
  return answer;
}

RobotCommands::Answer RobotCommands::TakeAnswer(std::unique_lock<std::mutex>& lock, std::optional<Answer>& slot) {
  answered_.wait(lock, [&slot] { return slot.has_value(); });
  Answer answer = std::move(*slot);
  slot.reset();
  return answer;
}

std::expected<CommandOutcome, CommandRefusal> RobotCommands::RunStop(std::unique_lock<std::mutex>& lock) {
  if (stop_requested_) return std::unexpected(CommandRefusal{409, "robot_busy", "another stop is under way"});
  stop_requested_ = true;
  posted_.notify_all();
  Answer answer = TakeAnswer(lock, stop_answer_);
  stop_requested_ = false;
  return answer;
}

bool RobotCommands::Pending() const {
  std::lock_guard lock(mutex_);
  return waiting_.has_value() || StopWaits();
}

bool RobotCommands::Idle() const {
  std::lock_guard lock(mutex_);
  return idle_;
}

bool RobotCommands::InHand() const {
  std::lock_guard lock(mutex_);
  return in_hand_ && !answer_;
}

bool RobotCommands::AwaitPosted(const std::atomic<bool>& stop) {
  std::unique_lock lock(mutex_);
  idle_ = true;
  // A short timeout: `stop` is set by a signal handler, which cannot notify.
  while (!waiting_ && !StopWaits() && !closed_ && !stop.load()) {
    posted_.wait_for(lock, std::chrono::milliseconds(50));
  }
  idle_ = false;
  return !closed_ && !stop.load();
}

void RobotCommands::CarryOutStop(TabletopScenario& scenario, Tick tick) {
  // The command in hand ends failed, and its client hears so with the tick it finished in.
  scenario.StopRobot("stopped: a stop command halted it");
  CommandOutcome outcome;
  outcome.t_start = outcome.t_end = scenario.seconds();
  outcome.tick = tick;
  RobotCommand stop;
  stop.action = CommandAction::kStop;
  CommandRow row = NewRow(stop, tick, false);
  row.end_tick = tick;
  row.outcome = OutcomeToJson(outcome);
  log_.push_back(std::move(row));
  {
    std::lock_guard lock(mutex_);
    if (stop_requested_) stop_answer_ = outcome;  // a replay's stop has no client
  }
  answered_.notify_all();
}

void RobotCommands::Reply(Answer answer) {
  {
    std::lock_guard lock(mutex_);
    if (!in_hand_ || answer_) return;  // Close answered already
    answer_ = std::move(answer);
  }
  answered_.notify_all();
}

std::optional<CommandRefusal> RobotCommands::Check(const RobotCommand& command) const {
  const bool holds_nothing_needed = command.action == CommandAction::kGrasp || command.action == CommandAction::kWeigh;
  if (holds_nothing_needed && held_) {
    return CommandRefusal{409, "robot_holding",
                          "the robot holds " + Id(held_->id) + "; put or release it first"};
  }
  const bool comes_down_on = holds_nothing_needed || command.action == CommandAction::kTouch;
  if (comes_down_on && command.object) {
    if (const std::optional<ObjectId> above = LyingOn(*command.object, command.nearby)) {
      return CommandRefusal{409, "object_covered",
                            Id(*above) + " lies on " + Id(command.object->id) + "; take it off first"};
    }
  }
  if (command.action == CommandAction::kPut && command.placement == Placement::kOn) {
    if (const std::optional<ObjectId> above = LyingOn(*command.reference, command.nearby)) {
      return CommandRefusal{409, "object_covered",
                            Id(*above) + " lies on " + Id(command.reference->id) + "; put it on " + Id(*above) + " instead"};
    }
  }
  const bool acts_on_held = command.action == CommandAction::kLift || command.action == CommandAction::kPut ||
                            command.action == CommandAction::kRelease;
  if (!acts_on_held) return std::nullopt;
  if (!held_ && command.action != CommandAction::kRelease) {
    return CommandRefusal{409, "not_holding", "the robot holds nothing; grasp an object first"};
  }
  if (command.object && (!held_ || held_->id != command.object->id)) {
    return CommandRefusal{409, "not_holding",
                          "the robot does not hold " + Id(command.object->id) +
                              (held_ ? "; it holds " + Id(held_->id) : std::string("; it holds nothing"))};
  }
  return std::nullopt;
}

void RobotCommands::Replay(std::vector<ScheduledCommand> schedule) {
  std::lock_guard lock(mutex_);
  schedule_.assign(std::make_move_iterator(schedule.begin()), std::make_move_iterator(schedule.end()));
  replaying_ = true;
}

void RobotCommands::PostScripted(Tick tick, const RobotCommand& command) {
  std::lock_guard lock(mutex_);
  schedule_.push_back({tick, command, true, std::nullopt});
}

void RobotCommands::SeeHand(Tick tick, HandNews news) {
  std::lock_guard lock(mutex_);
  hand_news_.emplace_back(tick, std::move(news));
}

void RobotCommands::Drain(TabletopScenario& scenario, Tick tick) {
  tick_ = tick;
  std::optional<RobotCommand> command;
  bool stop = false;
  std::vector<ScheduledCommand> due;
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    for (; !hand_news_.empty() && hand_news_.front().first <= tick; hand_news_.pop_front()) {
      scenario.SeeHand(hand_news_.front().second);
    }
    // In lock-step a command starts only once the scene's script (the user's and the robot's)
    // has played out, at the same tick whenever it was posted; a stop halts at once.
    const bool script = scenario.script_running() || script_playing_;
    if (!lock_step_ || !script) command = std::exchange(waiting_, std::nullopt);
    stop = StopWaits();
    while (!schedule_.empty() && schedule_.front().tick <= tick) {
      due.push_back(std::move(schedule_.front()));
      schedule_.pop_front();
    }
  }
  if (stop) CarryOutStop(scenario, tick);
  for (ScheduledCommand& entry : due) TakeScheduled(scenario, entry, tick, command);
  if (command) {
    Start(scenario, *command, tick, false);
  } else if (!script_queue_.empty() && !scenario.robot_busy()) {
    // The scene's robot actions start one after another, each as soon as the robot is free.
    const RobotCommand next = std::move(script_queue_.front());
    script_queue_.pop_front();
    Start(scenario, next, tick, true);
  }
}

void RobotCommands::TakeScheduled(TabletopScenario& scenario, ScheduledCommand& due, Tick tick,
                                  std::optional<RobotCommand>& command) {
  if (due.refusal) {
    Refuse(NewRow(due.command, tick, due.scripted), *due.refusal, due.scripted);
  } else if (due.command.action == CommandAction::kStop) {
    CarryOutStop(scenario, tick);
  } else if (due.scripted) {
    script_queue_.push_back(std::move(due.command));
  } else {
    command = std::move(due.command);
  }
}

CommandRow RobotCommands::NewRow(const RobotCommand& command, Tick tick, bool scripted) {
  CommandRow row;
  row.seq = next_seq_++;
  row.tick = tick;
  row.action = ActionName(command.action);
  row.command = CommandToJson(command, scripted);
  return row;
}

void RobotCommands::Start(TabletopScenario& scenario, const RobotCommand& command, Tick tick, bool scripted) {
  CommandRow row = NewRow(command, tick, scripted);
  if (!scripted && script_playing_) {
    return Refuse(std::move(row), kScriptBusy, false);  // the scene's script has the robot first
  }
  if (auto refused = Check(command)) return Refuse(std::move(row), *refused, scripted);
  const std::expected<RobotCommand, CommandRefusal> placed = Placed(command, scenario.skills(), held_);
  if (!placed) return Refuse(std::move(row), placed.error(), scripted);
  const double t_start = scenario.seconds();
  const std::optional<HeldObject> held = held_;
  log_.push_back(row);  // logged as it starts; its end replaces the row
  running_ = std::move(row);
  running_object_ = command.object ? command.object->id : held ? held->id : 0;
  const bool grasps = command.action == CommandAction::kGrasp || command.action == CommandAction::kWeigh;
  running_grasp_.reset();
  if (grasps && command.object) running_grasp_ = HeldObject{command.object->id, command.object->size};
  running_scripted_ = scripted;
  const bool started = scenario.TryRun(
      [placed, held](Skills& skills) { return MakeProcedure(skills, *placed, held); },
      [this, &scenario, command, t_start](const RobotRecord& record) { OnDone(scenario, command, t_start, record); });
  if (!started) {
    log_.pop_back();
    Refuse(*std::exchange(running_, std::nullopt), kScriptBusy, scripted);
  }
}

void RobotCommands::Refuse(CommandRow row, const CommandRefusal& refusal, bool scripted) {
  row.end_tick = row.tick;
  row.outcome = RefusalToJson(refusal);
  log_.push_back(std::move(row));
  if (!scripted) return Reply(std::unexpected(refusal));
  FinishedCommand finished;
  finished.outcome.succeeded = false;
  finished.outcome.reason = refusal.message;
  finished.scripted = true;
  finished_ = std::move(finished);
}

void RobotCommands::OnDone(TabletopScenario& scenario, const RobotCommand& command, double t_start,
                           const RobotRecord& record) {
  FinishedCommand finished;
  finished.scripted = std::exchange(running_scripted_, false);
  running_grasp_.reset();
  CommandOutcome& outcome = finished.outcome;
  outcome.succeeded = record.outcome.ok();
  outcome.reason = record.outcome.reason;
  outcome.t_start = t_start;
  outcome.t_end = static_cast<double>(record.end_step + 1) * kControlPeriodSeconds;
  outcome.object = running_object_;
  const ObjectId object = outcome.object;
  if (outcome.succeeded && command.action == CommandAction::kTouch) {
    finished.acts.push_back({RobotActKind::kTouched, object, 0.0});
  }
  if (outcome.succeeded && command.action == CommandAction::kWeigh) {
    outcome.weight = Weighing{record.outcome.value, record.outcome.spread};
    finished.acts.push_back({RobotActKind::kWeighed, object, record.outcome.value});
  }
  // What the gripper holds decides grasped and released, whatever the procedure: a lift that
  // dropped the object released it too.
  const bool holding = scenario.robot_holding();
  if (!held_ && holding && command.object) {
    held_ = HeldObject{command.object->id, command.object->size};
    finished.acts.push_back({RobotActKind::kGrasped, held_->id, 0.0});
  } else if (held_ && !holding) {
    finished.acts.push_back({RobotActKind::kReleased, held_->id, 0.0});
    held_.reset();
  }
  if (running_) {
    running_->end_tick = tick_;
    running_->outcome = OutcomeToJson(outcome);
    log_.push_back(*std::exchange(running_, std::nullopt));
  }
  finished_ = std::move(finished);
}

std::optional<FinishedCommand> RobotCommands::TakeFinished() { return std::exchange(finished_, std::nullopt); }

std::vector<RobotAct> RobotCommands::TakeGripChanges(const TabletopScenario& scenario) {
  const bool holding = scenario.robot_holding();
  if (!held_ && holding && running_grasp_) {
    held_ = *running_grasp_;
    return {{RobotActKind::kGrasped, held_->id, 0.0}};
  }
  if (!held_ || holding) return {};
  const ObjectId released = held_->id;
  held_.reset();
  return {{RobotActKind::kReleased, released, 0.0}};
}

void RobotCommands::Deliver(const FinishedCommand& finished, Tick tick) {
  if (finished.scripted) return;  // no client waits on the scene's own action
  CommandOutcome outcome = finished.outcome;
  outcome.tick = tick;
  Reply(outcome);
}

void RobotCommands::Close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    waiting_.reset();
    const Answer ended = std::unexpected(
        CommandRefusal{409, "robot_stopped", "the robot stopped before it finished: the recording ended"});
    if (in_hand_ && !answer_) answer_ = ended;
    if (StopWaits()) stop_answer_ = ended;
  }
  answered_.notify_all();
  posted_.notify_all();
}

}  // namespace simrip
