// SimRip — every scenario SimRip can record, of both kinds: scripted inputs that feed the
// mental model directly, and tabletop scenarios where the plant and Ripley's controller run
// and the model hears only the robot's sensors.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plant/scenarios/scene.hpp"
#include "recorder/input_source.hpp"
#include "recorder/robot_commands.hpp"

namespace simrip {

struct CatalogEntry {
  ScenarioInfo info;
  bool tabletop = false;  //!< runs the plant; writes ground truth beside the episode
};

const std::vector<CatalogEntry>& ScenarioCatalog();
const CatalogEntry* FindScenario(const std::string& name);

//! The input source for `name` (which must be in the catalogue). A tabletop scenario writes
//! its ground truth to `truth_path` unless that is empty, and its robot takes `commands`
//! (may be null; scripted scenarios have no robot to command).
std::unique_ptr<InputSource> MakeInputSource(const std::string& name, std::uint64_t seed,
                                             const WorldModel& model, const std::filesystem::path& truth_path,
                                             RobotCommands* commands = nullptr);

//! The input source for a tabletop of the user's own, as MakeInputSource's for a tabletop
//! scenario: the plant runs `scene`, and `seed` drives its sensor noise.
std::unique_ptr<InputSource> MakeSceneSource(const Scene& scene, std::uint64_t seed, const WorldModel& model,
                                             const std::filesystem::path& truth_path,
                                             RobotCommands* commands = nullptr);

}  // namespace simrip
