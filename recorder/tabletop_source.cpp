#include "recorder/tabletop_source.hpp"

#include <stdexcept>

#include "robot/body_io.hpp"

namespace simrip {
namespace {

constexpr Tick kTruthPeriod = 10;   //!< ticks between truth samples: 10 Hz, as the track
constexpr Tick kTruthCommit = 100;  //!< ticks between truth commits: as the episode's

}  // namespace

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

TabletopSource::TabletopSource(std::unique_ptr<TabletopScenario> scenario, std::uint64_t seed,
                               const WorldModel& model, const std::filesystem::path& truth_path,
                               const PerceptionConfig& perception)
    : scenario_(std::move(scenario)),
      steps_per_tick_(model.dt / kControlPeriod),
      camera_({}, scenario_->plant().config().arm, seed),
      perception_(model, scenario_->plant().config().arm, camera_.intrinsics(), perception) {
  if (steps_per_tick_ <= 0 || model.dt % kControlPeriod != std::chrono::nanoseconds(0)) {
    throw std::invalid_argument("the world's tick must be a whole number of 5 ms control periods");
  }
  if (!truth_path.empty()) {
    truth_ = std::make_unique<TruthLog>(truth_path);
    truth_->WriteObjects(scenario_->plant());
    truth_->WriteState(scenario_->plant(), 0);
  }
}

TickInput TabletopSource::InputFor(Tick tick, const World& belief) {
  TickInput input;
  // The frame is taken before the plant steps, at the instant the belief describes.
  if (camera_.Due(scenario_->step_count())) {
    const CameraFrame frame = camera_.Capture(scenario_->plant(), scenario_->step_count());
    perception_.OnFrame(frame.image, scenario_->sensors().joint_angles, belief.Save(), tick, input);
  }
  for (std::int64_t i = 0; i < steps_per_tick_; ++i) scenario_->Step();
  input.robot = ReadingOf(scenario_->sensors(), scenario_->plant().config().arm.gripper.max_opening);
  if (truth_ && tick % kTruthPeriod == 0) truth_->WriteState(scenario_->plant(), tick);
  if (truth_ && tick % kTruthCommit == 0) truth_->Commit();
  return input;
}

}  // namespace simrip
