#include "tabletop/tabletop_source.hpp"

#include <stdexcept>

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

bool TabletopSource::Idle() const {
  return !scenario_->script_running() && (commands_ == nullptr || !commands_->Pending());
}

void TabletopSource::Flush() { feed_->Settle(); }

TabletopSource::TabletopSource(std::unique_ptr<TabletopScenario> scenario, std::uint64_t seed,
                               const WorldModel& model, const std::filesystem::path& truth_path,
                               const TabletopOptions& options, RobotCommands* commands)
    : scenario_(std::move(scenario)),
      camera_({}, scenario_->plant().config().arm, seed),
      perception_(model, scenario_->plant().config().arm, camera_.intrinsics(), options.perception),
      max_gripper_opening_(scenario_->plant().config().arm.gripper.max_opening),
      commands_(commands) {
  const std::int64_t steps_per_tick = model.dt / kControlPeriod;
  if (steps_per_tick <= 0 || model.dt % kControlPeriod != std::chrono::nanoseconds(0)) {
    throw std::invalid_argument("the world's tick must be a whole number of 5 ms control periods");
  }
  if (!truth_path.empty()) {
    truth_ = std::make_unique<TruthLog>(truth_path);
    truth_->WriteObjects(scenario_->plant());
    truth_->WriteState(scenario_->plant(), 0);
  }
  feed_ = std::make_unique<PlantFeed>(*scenario_, camera_, truth_.get(), steps_per_tick, options.plant_runs_ahead,
                                      commands_);
}

TabletopSource::~TabletopSource() {
  if (commands_) commands_->Close();  // a client still waiting hears that the robot stopped
}

TickInput TabletopSource::InputFor(Tick tick, const World& belief) {
  const PlantTick plant = feed_->Next();
  TickInput input;
  // The frame was taken before the plant stepped into `tick`: at the instant the belief describes.
  if (plant.frame) perception_.OnFrame(plant.frame->image, plant.at_frame.joint_angles, belief.Save(), tick, input);
  input.robot = ReadingOf(plant.sensed, max_gripper_opening_);
  log_.insert(log_.end(), plant.log.begin(), plant.log.end());
  if (plant.command) {
    input.acts = plant.command->acts;
    commands_->Deliver(*plant.command, tick);
  }
  return input;
}

}  // namespace simrip
