// SimRip — the one registry of built-in scenarios, of both kinds: scripted inputs that feed the
// mental model directly (scripted/), and tabletops where the plant and Ripley's controller run
// and the model hears only the robot's sensors (plant/scenarios/). Each scenario's name,
// description and length are written here once; the kinds' libraries only build them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plant/scenarios/scene.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "recorder/input_source.hpp"
#include "scripted/scripted_scenario.hpp"
#include "tabletop/robot_commands.hpp"

namespace simrip {

//! How a built-in scenario describes itself to people choosing one.
struct ScenarioInfo {
  std::string name;               //!< e.g. "drag"
  std::string description;        //!< one line
  double default_seconds = 10.0;  //!< long enough for the script to play out and settle
};

struct CatalogEntry {
  ScenarioInfo info;
  bool tabletop = false;  //!< runs the plant; writes ground truth beside the episode
  //! Exactly one is set: a scripted scenario's builder, or a tabletop's scene layout.
  std::unique_ptr<ScriptedScenario> (*script)(std::uint64_t seed, const WorldModel& model) = nullptr;
  Scene (*lay_out)(std::uint64_t seed) = nullptr;
};

//! Every built-in scenario, scripted ones first, in a fixed order.
const std::vector<CatalogEntry>& ScenarioCatalog();
//! Null for unknown names.
const CatalogEntry* FindScenario(std::string_view name);

//! The built-ins of one kind, in the catalogue's order.
const std::vector<ScenarioInfo>& ScriptedScenarios();
const std::vector<ScenarioInfo>& TabletopScenarios();

//! The named scripted scenario at tick 0; null when no scripted scenario has that name.
std::unique_ptr<ScriptedScenario> MakeScriptedScenario(std::string_view name, std::uint64_t seed,
                                                       const WorldModel& model);

//! The scene the named tabletop built-in lays out for `seed`, named, described and timed as the
//! catalogue lists it; nothing for unknown names and scripted ones.
std::optional<Scene> BuiltInScene(std::string_view name, std::uint64_t seed);

//! The named tabletop built-in at step 0, laid out and scripted from `seed`; null for unknown names.
std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed);

//! The input source for `name` (which must be in the catalogue). A tabletop scenario writes
//! its ground truth to `truth_path` unless that is empty, and its robot takes `commands`
//! (may be null; scripted scenarios have no robot to command). `in_step` keeps a tabletop's
//! plant in step with the model instead of running ahead (lock-step recording).
std::unique_ptr<InputSource> MakeInputSource(const std::string& name, std::uint64_t seed,
                                             const WorldModel& model, const std::filesystem::path& truth_path,
                                             RobotCommands* commands = nullptr, bool in_step = false);

//! The input source for a tabletop of the user's own, as MakeInputSource's for a tabletop
//! scenario: the plant runs `scene`, and `seed` drives its sensor noise.
std::unique_ptr<InputSource> MakeSceneSource(const Scene& scene, std::uint64_t seed, const WorldModel& model,
                                             const std::filesystem::path& truth_path,
                                             RobotCommands* commands = nullptr, bool in_step = false);

}  // namespace simrip
