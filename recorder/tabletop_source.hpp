// SimRip — a tabletop scenario as the mental model's input: the ground-truth plant and
// Ripley's controller step every 5 ms; each 10 ms tick hands the world the latest
// proprioception, so the self-image follows the real arm, and every head-camera frame (10 Hz)
// goes through perception, which turns it into observations against the model's belief.
// The world learns of objects and the user only that way. The truth goes to its own file.
#pragma once

#include <filesystem>
#include <memory>

#include "perception/perception.hpp"
#include "plant/head_camera.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "plant/truth_log.hpp"
#include "recorder/input_source.hpp"

namespace simrip {

class TabletopSource final : public InputSource {
 public:
  //! `truth_path` empty: no truth file. The model's tick must be a whole number of 5 ms steps.
  TabletopSource(std::unique_ptr<TabletopScenario> scenario, std::uint64_t seed, const WorldModel& model,
                 const std::filesystem::path& truth_path, const PerceptionConfig& perception = {});

  TickInput InputFor(Tick tick, const World& belief) override;

  const TabletopScenario& scenario() const { return *scenario_; }
  const Perception& perception() const { return perception_; }

 private:
  std::unique_ptr<TabletopScenario> scenario_;
  std::int64_t steps_per_tick_;
  HeadCamera camera_;
  Perception perception_;
  std::unique_ptr<TruthLog> truth_;
};

//! What the world is told of a proprioception sample: float, as the sensor reports.
RobotReading ReadingOf(const Proprioception& sensed, double max_gripper_opening);

}  // namespace simrip
