// SimRip — recording a built-in scenario into a new episode file, headless or at real time.
#pragma once

#include <atomic>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "recorder/recorder.hpp"
#include "plant/scenarios/scene.hpp"
#include "tabletop/robot_commands.hpp"
#include "scripted/scripted_scenario.hpp"

namespace simrip {

struct RecordingPlan {
  std::string scenario = "reference";  //!< a built-in scenario's name, or the scene's
  //! A tabletop of the user's own (--scene), run instead of a built-in; `scenario` is its name.
  std::optional<Scene> scene;
  std::string scene_file;  //!< the name of the file the scene came from, for the metadata
  std::uint64_t seed = 1;
  Tick ticks = 0;          //!< how many ticks to record; 0 means until `stop` is set
  bool real_time = false;  //!< pace ticks to the wall clock (the demo) or run flat out
  //! Let time pass only while the tabletop has something to play (its script, a command) and
  //! wait for `commands` otherwise, ignoring the wall clock: the same scene, seed and commands
  //! give the same episode however loaded the machine is. Needs a tabletop and `commands`.
  bool lock_step = false;
  double pace = 1.0;       //!< episode seconds per wall second when real_time
  WorldModel model;
  RecorderOptions options;
  //! A tabletop scenario's robot takes clients' commands from here (simrip demo); may be null.
  RobotCommands* commands = nullptr;
  //! A command log to replay (simrip record --replay): each command is taken up at its tick,
  //! by a robot of the recording's own when `commands` is null. The scene's robot actions are
  //! in the log, so a replay does not play them again.
  std::optional<std::vector<ScheduledCommand>> replay;
};

//! The metadata a new episode of `plan` starts with: id (made unique by a random suffix),
//! scenario, seed, version, wall clock and the scene file's name; never the tabletop's true
//! layout, which the truth file keeps (plant/truth_log.hpp).
EpisodeMeta MetaFor(const RecordingPlan& plan);

//! Records `plan` into the new file `out` until its ticks are done or `stop` is set, then
//! finishes the episode. `on_commit` hears each committed tick (progress, readiness).
//! Without a scene, the scenario must be in the catalogue (tabletop/scenario_registry.hpp); a
//! tabletop (a scene or a tabletop scenario) also writes its ground truth beside `out`
//! (plant/truth_log.hpp).
std::expected<Tick, StoreError> RecordScenario(const RecordingPlan& plan, const std::filesystem::path& out,
                                               const std::atomic<bool>& stop,
                                               const std::function<void(Tick)>& on_commit = {});

}  // namespace simrip
