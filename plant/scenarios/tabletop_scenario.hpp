// SimRip — a tabletop scenario: a plant laid out from a Scene, Ripley's controller running the
// procedures the scene's script (or a client) asks for, and the user's scripted hand and seat,
// advanced one 5 ms control step at a time. Same scene and seed, same run, bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/arm_controller.hpp"
#include "control/hand_watch.hpp"
#include "control/procedures.hpp"
#include "plant/plant.hpp"
#include "plant/scenarios/scene.hpp"
#include "plant/scenarios/user_actions.hpp"

namespace simrip {

//! A robot procedure the script ran, and how it ended.
struct RobotRecord {
  std::string procedure;   //!< e.g. "weigh"
  ProcedureOutcome outcome;
  std::int64_t end_step = 0;  //!< the step during which it finished
};

class TabletopScenario {
 public:
  //! The scene at step 0: the robot watching scene.look_at (held there with gravity
  //! compensation), the user at scene.seat, the objects resting where the scene puts them, and
  //! the actions at 0 begun. An action at `at` > 0 starts on step llround(at / 5 ms), before
  //! anything moves; pushes and drags aim at their object where it lies when they fall due,
  //! weighs where the scene laid it out.
  //! `seed` fixes the sensor noise. Throws std::invalid_argument for an action naming an object
  //! the scene lacks, std::runtime_error when the robot cannot face look_at.
  TabletopScenario(const Scene& scene, std::uint64_t seed);
  ~TabletopScenario();
  TabletopScenario(const TabletopScenario&) = delete;
  TabletopScenario& operator=(const TabletopScenario&) = delete;

  //! One 5 ms control step: the script's actions due now, the robot's tick, the plant's step.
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
  //! True while the scene's script has anything left to play: an action still due (but one
  //! amid the commands, which waits for time to pass), the user's hand or seat moving, or a
  //! robot procedure running or queued (a client's included).
  bool script_running() const;
  //! Stops the robot where it is (a client's stop): the running procedure ends failed with
  //! `reason` (its `done` hears it), queued ones are dropped, the arm holds its pose and the
  //! gripper stays as it is. False when no procedure ran or waited.
  bool StopRobot(const std::string& reason);
  //! True while the gripper holds something, as far as the robot knows.
  bool robot_holding() const { return skills_.holding().has_value(); }
  //! The robot's skills as they stand: what it holds, where it can set it down.
  const Skills& skills() const { return skills_; }
  //! What a camera frame, through perception, showed of the user's hand: the robot's
  //! procedures wait while the hand is in their way (control/hand_watch.hpp).
  void SeeHand(const HandNews& news) { hand_watch_.See(news); }
  const HandWatch& hand_watch() const { return hand_watch_; }

  //! Takes the script's robot actions (look_at, wait, weigh) out of the plant before the first
  //! step, in the order they fall due, so that whoever drives the robot (the tabletop source,
  //! through the robot's command path) carries them out; the plant then plays only the user's.
  //! Throws std::logic_error once a step has run.
  std::vector<SceneAction> TakeRobotScript();
  const Scene& scene() const { return scene_; }
  //! Runs a procedure from outside the script (a client's command) when the robot is idle:
  //! built now, it starts on the next step; `done` hears how it ended, during the step it
  //! finishes in. Answers false, doing nothing, while the script's own procedures run or wait.
  bool TryRun(std::function<std::unique_ptr<Procedure>(Skills&)> make, std::function<void(const RobotRecord&)> done);

 private:
  static PlantConfig ConfigFor(const Scene& scene, std::uint64_t seed);
  const SceneObject* ObjectFor(const SceneAction& action) const;
  //! `object` moved to where it lies now, or nullopt when it is not lying on the table (held
  //! up, fallen off): the user leaves it alone then.
  std::optional<SceneObject> WhereItLies(const SceneObject& object) const;
  void Perform(const SceneAction& action);
  //! Queues a robot procedure, built when the one before it ends (so it starts from there).
  void QueueRobot(std::function<std::unique_ptr<Procedure>(Skills&)> make);

  Scene scene_;
  Plant plant_;
  ArmController controller_;
  HandWatch hand_watch_;
  Skills skills_;
  UserActor user_;
  std::vector<std::pair<std::int64_t, std::size_t>> later_;  //!< (step, action index), by step
  std::size_t next_later_ = 0;
  std::deque<std::function<std::unique_ptr<Procedure>(Skills&)>> queue_;
  std::unique_ptr<Procedure> procedure_;
  std::function<void(const RobotRecord&)> on_done_;  //!< the running procedure's, if TryRun's
  std::vector<RobotRecord> log_;
  std::int64_t steps_ = 0;
};

}  // namespace simrip
