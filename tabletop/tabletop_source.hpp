// SimRip — a tabletop scenario as the mental model's input: the ground-truth plant and
// Ripley's controller step every 5 ms; each 10 ms tick hands the world the latest
// proprioception, so the self-image follows the real arm, and every head-camera frame (10 Hz)
// goes through perception, which turns it into observations against the model's belief.
// The world learns of objects and the user only that way. The truth goes to its own file.
// The scene's robot actions go through the robot's command path, aimed at the belief.
#pragma once

#include <filesystem>
#include <memory>

#include "perception/perception.hpp"
#include "plant/head_camera.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "plant/truth_log.hpp"
#include "recorder/input_source.hpp"
#include "tabletop/plant_feed.hpp"
#include "tabletop/robot_commands.hpp"

namespace simrip {

//! How a tabletop source runs. The plant's side may run ahead on the second core (recording
//! and the demo); tests that read the plant's truth beside each tick keep it in step.
struct TabletopOptions {
  PerceptionConfig perception;
  bool plant_runs_ahead = true;
};

class TabletopSource final : public InputSource {
 public:
  //! `truth_path` empty: no truth file. The model's tick must be a whole number of 5 ms steps.
  //! `commands` (may be null): clients' commands for the robot (simrip demo); it must outlive
  //! the source, which closes it when it goes. Without it the source keeps a robot of its own,
  //! for the scene's robot actions.
  TabletopSource(std::unique_ptr<TabletopScenario> scenario, std::uint64_t seed, const WorldModel& model,
                 const std::filesystem::path& truth_path, const TabletopOptions& options = {},
                 RobotCommands* commands = nullptr);
  ~TabletopSource() override;

  //! What the robot did for a client's command reaches the model as the acts of the tick it
  //! finished in, and the client hears the outcome once that input is handed out.
  TickInput InputFor(Tick tick, const World& belief) override;
  //! The command log's rows of the ticks handed out since the last call.
  std::vector<CommandRow> TakeCommandLog() override { return std::exchange(log_, {}); }
  //! The scene's script has played out and no client's command runs or waits. Meaningful
  //! only with the plant in step (not running ahead).
  bool Idle() const override;
  //! Writes and commits the truth at the tick time stands still at (the plant in step).
  void Flush() override;

  //! The plant, in step with the last tick handed out unless it runs ahead.
  const TabletopScenario& scenario() const { return *scenario_; }
  const Perception& perception() const { return perception_; }

 private:
  std::unique_ptr<TabletopScenario> scenario_;
  HeadCamera camera_;
  Perception perception_;
  double max_gripper_opening_;
  std::unique_ptr<TruthLog> truth_;
  //! The scene's robot actions due by `tick`: their commands join the robot's script queue
  //! kScriptLead ticks on, a tick the plant has not produced yet however far ahead it runs.
  void FollowRobotScript(Tick tick, const World& belief);

  std::unique_ptr<RobotCommands> own_commands_;
  RobotCommands* commands_;
  std::vector<SceneAction> robot_script_;  //!< the scene's robot actions, in the order due
  std::size_t next_robot_ = 0;
  int script_in_flight_ = 0;  //!< robot actions posted and not yet ended
  double dt_seconds_;
  std::vector<CommandRow> log_;
  std::unique_ptr<PlantFeed> feed_;  //!< last: it may run the members above on its own thread
};

//! The command that carries the scene's robot action out, aimed at the belief: a weigh's object
//! resolves to the model object nearest (on the table's plane) where the scene placed it.
//! Nullopt when the model has no object within 10 cm of there (the source then waits for one,
//! up to 5 s after the action fell due, before dropping the action).
std::optional<RobotCommand> ScriptedCommand(const SceneAction& action, const Scene& scene, const WorldState& belief);

//! What the world is told of a proprioception sample: float, as the sensor reports.
RobotReading ReadingOf(const Proprioception& sensed, double max_gripper_opening);

}  // namespace simrip
