#include "recorder/scenario_catalog.hpp"

#include <stdexcept>

#include "plant/scenarios/tabletop_scenarios.hpp"
#include "recorder/tabletop_source.hpp"

namespace simrip {

const std::vector<CatalogEntry>& ScenarioCatalog() {
  static const std::vector<CatalogEntry> kCatalog = [] {
    std::vector<CatalogEntry> catalog;
    for (const ScenarioInfo& info : Scenarios()) catalog.push_back({info, false});
    for (const ScenarioInfo& info : TabletopScenarios()) catalog.push_back({info, true});
    return catalog;
  }();
  return kCatalog;
}

const CatalogEntry* FindScenario(const std::string& name) {
  for (const CatalogEntry& entry : ScenarioCatalog()) {
    if (entry.info.name == name) return &entry;
  }
  return nullptr;
}

std::unique_ptr<InputSource> MakeInputSource(const std::string& name, std::uint64_t seed,
                                             const WorldModel& model, const std::filesystem::path& truth_path,
                                             RobotCommands* commands) {
  if (auto scripted = MakeScenario(name, seed, model)) return std::make_unique<ScriptSource>(std::move(scripted));
  if (auto tabletop = MakeTabletopScenario(name, seed)) {
    return std::make_unique<TabletopSource>(std::move(tabletop), seed, model, truth_path, TabletopOptions{}, commands);
  }
  throw std::invalid_argument("unknown scenario " + name);
}

std::unique_ptr<InputSource> MakeSceneSource(const Scene& scene, std::uint64_t seed, const WorldModel& model,
                                             const std::filesystem::path& truth_path, RobotCommands* commands) {
  return std::make_unique<TabletopSource>(MakeSceneScenario(scene, seed), seed, model, truth_path, TabletopOptions{},
                                          commands);
}

}  // namespace simrip
