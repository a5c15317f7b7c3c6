// SimRip — a tabletop scenario as the mental model's input: the ground-truth plant and
// Ripley's controller step every 5 ms; each 10 ms tick hands the world the latest
// proprioception, so the self-image follows the real arm. The truth goes to its own file.
#pragma once

#include <filesystem>
#include <memory>

#include "plant/scenarios/tabletop_scenario.hpp"
#include "plant/truth_log.hpp"
#include "world/scripted_scenario.hpp"

namespace simrip {

class TabletopSource final : public ScriptedScenario {
 public:
  //! `truth_path` empty: no truth file. The model's tick must be a whole number of 5 ms steps.
  TabletopSource(std::unique_ptr<TabletopScenario> scenario, const WorldModel& model,
                 const std::filesystem::path& truth_path);

  TickInput InputFor(Tick tick) override;

  const TabletopScenario& scenario() const { return *scenario_; }

 private:
  std::unique_ptr<TabletopScenario> scenario_;
  std::int64_t steps_per_tick_;
  std::unique_ptr<TruthLog> truth_;
};

//! What the world is told of a proprioception sample: float, as the sensor reports.
RobotReading ReadingOf(const Proprioception& sensed, double max_gripper_opening);

}  // namespace simrip
