// SimRip — the one registry: every built-in scenario's name, description and length beside
// its builder.
#include "tabletop/scenario_registry.hpp"

#include <stdexcept>

#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/tabletop_scenarios.hpp"
#include "tabletop/tabletop_source.hpp"

namespace simrip {
namespace {

CatalogEntry Scripted(ScenarioInfo info, std::unique_ptr<ScriptedScenario> (*script)(std::uint64_t, const WorldModel&)) {
  return {std::move(info), false, script, nullptr};
}

CatalogEntry Tabletop(ScenarioInfo info, Scene (*lay_out)(std::uint64_t)) {
  return {std::move(info), true, nullptr, lay_out};
}

std::vector<ScenarioInfo> InfosOfKind(bool tabletop) {
  std::vector<ScenarioInfo> infos;
  for (const CatalogEntry& entry : ScenarioCatalog()) {
    if (entry.tabletop == tabletop) infos.push_back(entry.info);
  }
  return infos;
}

TabletopOptions OptionsFor(bool in_step) {
  TabletopOptions options;
  options.plant_runs_ahead = !in_step;
  return options;
}

//! Feeds the model a scripted scenario's inputs: it reads nothing of the belief.
class ScriptSource final : public InputSource {
 public:
  explicit ScriptSource(std::unique_ptr<ScriptedScenario> script) : script_(std::move(script)) {}
  TickInput InputFor(Tick tick, const World&) override { return script_->InputFor(tick); }

 private:
  std::unique_ptr<ScriptedScenario> script_;
};

}  // namespace

const std::vector<CatalogEntry>& ScenarioCatalog() {
  static const std::vector<CatalogEntry> kCatalog = [] {
    std::vector<CatalogEntry> catalog;
    catalog.push_back(Scripted(
        {"reference", "20 objects, one pushed every 0.5 s, the arm moving, the user changing seat", 60.0},
        &MakeReferenceScript));
    catalog.push_back(
        Scripted({"bounce", "six balls thrown onto the table roll, collide and come to rest", 10.0}, &MakeBounceScript));
    catalog.push_back(Scripted(
        {"leave_return", "a ball rolls out of view, is simulated unseen, and rolls back", 10.0}, &MakeLeaveReturnScript));
    catalog.push_back(Tabletop(
        {"drag", "the user's hand hooks a ball and pulls it across the table toward the user's edge", 8.0},
        &DragScene));
    catalog.push_back(Tabletop(
        {"roll_out", "the robot sees a block, turns away; the user's hand flicks a ball out of view into the block",
         9.0},
        &RollOutScene));
    catalog.push_back(Tabletop(
        {"look_around", "the robot turns its head left, right and back, so objects leave and re-enter its view",
         22.0},
        &LookAroundScene));
    catalog.push_back(Tabletop(
        {"occlusion", "the user's hand hovers between the camera and a block for a while, then withdraws", 6.0},
        &OcclusionScene));
    catalog.push_back(
        Tabletop({"weigh", "two look-alike blocks of 0.1 and 0.2 kg; the robot weighs each in turn", 40.0}, &WeighScene));
    catalog.push_back(Tabletop(
        {"crowd", "20 tokens (5 colours, 2 sizes, balls and blocks) laid out apart on the table", 2.0}, &CrowdScene));
    catalog.push_back(Tabletop(
        {"user_moves", "the user walks to another seat along the far side while the objects stay put", 6.0},
        &UserMovesScene));
    catalog.push_back(Tabletop(
        {"glance_and_drag",
         "the robot glances at the user, then watches five tokens while the user drags the red ball toward their edge",
         10.0},
        &GlanceAndDragScene));
    catalog.push_back(Tabletop(
        {"grounding",
         "three look-alike blue blocks, one light, among distractors; the robot glances at the user, who then moves "
         "to the other end of the far side",
         14.0},
        &GroundingScene));
    return catalog;
  }();
  return kCatalog;
}

const CatalogEntry* FindScenario(std::string_view name) {
  for (const CatalogEntry& entry : ScenarioCatalog()) {
    if (entry.info.name == name) return &entry;
  }
  return nullptr;
}

const std::vector<ScenarioInfo>& ScriptedScenarios() {
  static const std::vector<ScenarioInfo> kInfos = InfosOfKind(false);
  return kInfos;
}

const std::vector<ScenarioInfo>& TabletopScenarios() {
  static const std::vector<ScenarioInfo> kInfos = InfosOfKind(true);
  return kInfos;
}

std::unique_ptr<ScriptedScenario> MakeScriptedScenario(std::string_view name, std::uint64_t seed,
                                                       const WorldModel& model) {
  const CatalogEntry* entry = FindScenario(name);
  return entry != nullptr && !entry->tabletop ? entry->script(seed, model) : nullptr;
}

std::optional<Scene> BuiltInScene(std::string_view name, std::uint64_t seed) {
  const CatalogEntry* entry = FindScenario(name);
  if (entry == nullptr || !entry->tabletop) return std::nullopt;
  Scene scene = entry->lay_out(seed);
  scene.name = entry->info.name;
  scene.description = entry->info.description;
  scene.seconds = entry->info.default_seconds;
  return scene;
}

std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed) {
  const std::optional<Scene> scene = BuiltInScene(name, seed);
  return scene ? MakeSceneScenario(*scene, seed) : nullptr;
}

std::unique_ptr<InputSource> MakeInputSource(const std::string& name, std::uint64_t seed,
                                             const WorldModel& model, const std::filesystem::path& truth_path,
                                             RobotCommands* commands, bool in_step) {
  if (auto scripted = MakeScriptedScenario(name, seed, model)) return std::make_unique<ScriptSource>(std::move(scripted));
  if (auto tabletop = MakeTabletopScenario(name, seed)) {
    return std::make_unique<TabletopSource>(std::move(tabletop), seed, model, truth_path, OptionsFor(in_step), commands);
  }
  throw std::invalid_argument("unknown scenario " + name);
}

std::unique_ptr<InputSource> MakeSceneSource(const Scene& scene, std::uint64_t seed, const WorldModel& model,
                                             const std::filesystem::path& truth_path, RobotCommands* commands,
                                             bool in_step) {
  return std::make_unique<TabletopSource>(MakeSceneScenario(scene, seed), seed, model, truth_path, OptionsFor(in_step),
                                          commands);
}

}  // namespace simrip
