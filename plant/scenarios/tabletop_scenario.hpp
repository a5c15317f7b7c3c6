// SimRip — a scripted tabletop scenario: a plant, Ripley's controller running procedures from
// the script, and the user's scripted hand and seat, advanced one 5 ms control step at a time.
// Same seed, same run, bit for bit: the seed fixes the sensor noise and the layout's jitter.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "control/arm_controller.hpp"
#include "control/procedures.hpp"
#include "plant/plant.hpp"

namespace simrip {

//! A robot procedure the script ran, and how it ended.
struct RobotRecord {
  std::string procedure;   //!< e.g. "weigh"
  ProcedureOutcome outcome;
  std::int64_t end_step = 0;  //!< the step during which it finished
};

class TabletopScenario {
 public:
  virtual ~TabletopScenario();
  TabletopScenario(const TabletopScenario&) = delete;
  TabletopScenario& operator=(const TabletopScenario&) = delete;

  //! One 5 ms control step: timed script events, the robot's tick, the plant's step.
  void Step();
  //! Steps until `seconds` of scenario time have passed since the start.
  void RunUntil(double seconds);

  std::int64_t step_count() const { return steps_; }
  double seconds() const { return static_cast<double>(steps_) * kControlPeriodSeconds; }
  const Plant& plant() const { return plant_; }
  const Proprioception& sensors() const { return plant_.sensors(); }
  //! The robot's finished procedures, in order.
  const std::vector<RobotRecord>& robot_log() const { return log_; }
  //! True while a procedure runs or waits in the robot's queue.
  bool robot_busy() const { return procedure_ != nullptr || !queue_.empty(); }
  //! True while the gripper holds something, as far as the robot knows.
  bool robot_holding() const { return skills_.holding().has_value(); }

  //! Runs a procedure from outside the script (a client's command) when the robot is idle:
  //! built now, it starts on the next step; `done` hears how it ended, during the step it
  //! finishes in. Answers false, doing nothing, while the script's own procedures run or wait.
  bool TryRun(std::function<std::unique_ptr<Procedure>(Skills&)> make, std::function<void(const RobotRecord&)> done);

 protected:
  //! The robot starts at `initial_pose`, held there with gravity compensation.
  TabletopScenario(std::uint64_t seed, const JointVector& initial_pose);

  //! Called at the start of every step, before anything moves: for events at set times.
  virtual void OnStep() {}

  //! Queues a robot procedure, built when the one before it ends (so it starts from there).
  void QueueRobot(std::function<std::unique_ptr<Procedure>(Skills&)> make);
  //! Queues a pause: the controller holds its pose for `seconds`.
  void QueueRobotPause(double seconds);

  PlantObjectIndex AddObject(const PlantObjectSpec& spec) { return plant_.AddObject(spec); }
  UserScript& user() { return plant_.user(); }
  const ArmModel& arm() const { return plant_.config().arm; }
  //! The layout's generator: seeded from the scenario's seed, apart from the sensor noise.
  std::mt19937_64& layout_random() { return layout_random_; }
  //! Uniform in [−amplitude, amplitude], from the layout's generator.
  double Jitter(double amplitude);

 private:
  static PlantConfig ConfigFor(std::uint64_t seed, const JointVector& initial_pose);

  Plant plant_;
  ArmController controller_;
  Skills skills_;
  std::mt19937_64 layout_random_;
  std::deque<std::function<std::unique_ptr<Procedure>(Skills&)>> queue_;
  std::unique_ptr<Procedure> procedure_;
  std::function<void(const RobotRecord&)> on_done_;  //!< the running procedure's, if TryRun's
  std::vector<RobotRecord> log_;
  std::int64_t steps_ = 0;
};

}  // namespace simrip
