#include "tabletop/tabletop_source.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "plant/scenarios/scene_file.hpp"
#include "robot/body_io.hpp"

namespace simrip {

RobotReading ReadingOf(const Proprioception& sensed, double max_gripper_opening) {
  RobotReading reading;
  for (int i = 0; i < kArmJoints; ++i) {
    reading.joints[i] = static_cast<float>(sensed.joint_angles[i]);
    reading.forces[i] = static_cast<float>(sensed.joint_torques[i]);
  }
  // 0 open .. 1 closed, as the world's reading counts it.
  reading.gripper = static_cast<float>(1.0 - sensed.gripper_opening / max_gripper_opening);
  return reading;
}

namespace {

//! Ticks between the model deciding on a robot action and the plant taking it up: one more
//! than the plant ever runs ahead, so the tick is the same however far ahead it is.
constexpr Tick kScriptLead = static_cast<Tick>(PlantFeed::kAhead) + 1;

//! m from where the scene placed a weigh's object within which a model object is it.
constexpr double kResolveRadius = 0.1;
//! s a weigh waits after it falls due for the model to see its object, then is dropped.
constexpr double kResolveWait = 5.0;

//! What perception's latest frame showed of the user's hand, for the robot's hand watch.
HandNews HandNewsOf(const Perception& perception) {
  HandNews news;
  if (const auto& seen = perception.hand_seen()) news.seen = HandZone{seen->hand.p_W.head<2>(), seen->hand.reach};
  if (const std::optional<render::Camera> camera = perception.camera()) {
    news.in_view = [camera = *camera](const Eigen::Vector3d& p_W) {
      const std::optional<Eigen::Vector2d> uv = render::Project(camera, p_W);
      return uv && uv->x() >= 0 && uv->y() >= 0 && uv->x() < camera.intrinsics.width && uv->y() < camera.intrinsics.height;
    };
  }
  return news;
}

CommandTarget TargetOf(const ObjectState& object) {
  const ObjectProperties& p = object.properties;
  const Vec3 size = p.shape == Shape::kBall ? Vec3{2 * p.radius, 2 * p.radius, 2 * p.radius} : p.size;
  return {object.id, object.body.position, size};
}

}  // namespace

std::optional<RobotCommand> ScriptedCommand(const SceneAction& action, const Scene& scene, const WorldState& belief) {
  RobotCommand command;
  switch (action.kind) {
    case SceneAction::Kind::kLookAt:
      command.action = CommandAction::kLookAt;
      command.point = Vec3{action.point.x(), action.point.y(), action.point.z()};
      return command;
    case SceneAction::Kind::kRobotWait:
      command.action = CommandAction::kWait;
      command.seconds = action.seconds;
      return command;
    case SceneAction::Kind::kWeigh: break;
    default: return std::nullopt;  // the user's
  }
  const auto placed = std::ranges::find(scene.objects, action.object, &SceneObject::name);
  if (placed == scene.objects.end()) return std::nullopt;
  const ObjectState* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const ObjectState& object : belief.objects) {
    if (object.status == ObjectStatus::kGone) continue;
    const double distance = std::hypot(object.body.position[0] - placed->position.x(), object.body.position[1] - placed->position.y());
    if (distance < best) {
      best = distance;
      nearest = &object;
    }
  }
  if (nearest == nullptr || best > kResolveRadius) return std::nullopt;
  command.action = CommandAction::kWeigh;
  command.object = TargetOf(*nearest);
  return command;
}

bool TabletopSource::Idle() const {
  return !scenario_->script_running() && !commands_->Pending() && next_robot_ == robot_script_.size() &&
         script_in_flight_ == 0;
}

void TabletopSource::Flush() { feed_->Settle(); }

TabletopSource::TabletopSource(std::unique_ptr<TabletopScenario> scenario, std::uint64_t seed,
                               const WorldModel& model, const std::filesystem::path& truth_path,
                               const TabletopOptions& options, RobotCommands* commands)
    : scenario_(std::move(scenario)),
      camera_({}, scenario_->plant().config().arm, seed),
      perception_(model, scenario_->plant().config().arm, camera_.intrinsics(), options.perception),
      max_gripper_opening_(scenario_->plant().config().arm.gripper.max_opening),
      own_commands_(commands == nullptr ? std::make_unique<RobotCommands>() : nullptr),
      commands_(commands != nullptr ? commands : own_commands_.get()),
      dt_seconds_(model.dt_seconds()) {
  const std::int64_t steps_per_tick = model.dt / kControlPeriod;
  if (steps_per_tick <= 0 || model.dt % kControlPeriod != std::chrono::nanoseconds(0)) {
    throw std::invalid_argument("the world's tick must be a whole number of 5 ms control periods");
  }
  if (!truth_path.empty()) {
    truth_ = std::make_unique<TruthLog>(truth_path);
    truth_->WriteScene(SceneToJson(scenario_->scene()));
    truth_->WriteObjects(scenario_->plant());
    truth_->WriteState(scenario_->plant(), 0);
  }
  // A replay's log holds the robot actions the scene's script asked for, at their ticks.
  robot_script_ = scenario_->TakeRobotScript();
  if (commands_->replaying()) robot_script_.clear();
  commands_->SetScriptPlaying(!robot_script_.empty());
  feed_ = std::make_unique<PlantFeed>(*scenario_, camera_, truth_.get(), steps_per_tick, options.plant_runs_ahead,
                                      commands_);
}

TabletopSource::~TabletopSource() {
  commands_->Close();  // a client still waiting hears that the robot stopped
}

TickInput TabletopSource::InputFor(Tick tick, const World& belief) {
  const PlantTick plant = feed_->Next();
  TickInput input;
  // The frame was taken before the plant stepped into `tick`: at the instant the belief describes.
  if (plant.frame) {
    perception_.OnFrame(plant.frame->image, plant.at_frame.joint_angles, belief.Save(), tick, input);
    // The robot hears of the hand as of the scripted commands: at a tick the plant has not produced.
    commands_->SeeHand(tick + kScriptLead, HandNewsOf(perception_));
  }
  input.robot = ReadingOf(plant.sensed, max_gripper_opening_);
  log_.insert(log_.end(), plant.log.begin(), plant.log.end());
  input.acts = plant.grip_changes;
  if (plant.command) {
    input.acts.insert(input.acts.end(), plant.command->acts.begin(), plant.command->acts.end());
    if (plant.command->scripted) --script_in_flight_;
    commands_->Deliver(*plant.command, tick);
  }
  FollowRobotScript(tick, belief);
  return input;
}

void TabletopSource::FollowRobotScript(Tick tick, const World& belief) {
  while (next_robot_ < robot_script_.size()) {
    const SceneAction& action = robot_script_[next_robot_];
    const Tick due = std::llround(action.at / dt_seconds_);
    if (due > tick) break;
    const std::optional<RobotCommand> command = ScriptedCommand(action, scenario_->scene(), belief.Save());
    // A weigh waits, and the actions after it with it, until the model has seen its object.
    if (!command && tick < due + std::llround(kResolveWait / dt_seconds_)) break;
    ++next_robot_;
    if (!command) continue;  // never seen: the action is dropped
    commands_->PostScripted(tick + kScriptLead, *command);
    ++script_in_flight_;
  }
  commands_->SetScriptPlaying(script_in_flight_ > 0 || next_robot_ < robot_script_.size());
}

}  // namespace simrip
