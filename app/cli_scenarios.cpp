// SimRip — `simrip scenarios`: the built-in scenarios, one per line; or one tabletop scenario's
// scene as a scene file, to start a layout of one's own from.
#include <iomanip>
#include <iostream>

#include "plant/scenarios/scene_file.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tabletop/scenario_registry.hpp"
#include "app/cli_commands.hpp"

namespace simrip {
namespace {

struct ScenariosArgs {
  std::string scene;  //!< a tabletop scenario whose scene to print
  std::uint64_t seed = 1;
};

int PrintScene(const ScenariosArgs& args) {
  const std::optional<Scene> scene = BuiltInScene(args.scene, args.seed);
  if (!scene) {
    std::string names;
    for (const ScenarioInfo& info : TabletopScenarios()) names.append(names.empty() ? "" : ", ").append(info.name);
    std::cerr << "simrip scenarios: '" << args.scene << "' is not a tabletop scenario; choose one of: " << names << "\n";
    return kExitUsage;
  }
  std::cout << SceneToJson(*scene) << "\n";
  return kExitOk;
}

int List() {
  for (const CatalogEntry& entry : ScenarioCatalog()) {
    std::cout << std::left << std::setw(14) << entry.info.name << " " << entry.info.description << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddScenariosCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand("scenarios", "List the built-in scenarios: name and description");
  auto args = std::make_shared<ScenariosArgs>();
  CLI::Option* scene = command->add_option(
      "--scene", args->scene, "print this tabletop scenario's scene as a scene file (docs/SCENES.md) instead");
  command->add_option("--seed", args->seed, "the seed the scene is laid out from")
      ->check(CLI::NonNegativeNumber)
      ->needs(scene)
      ->capture_default_str();
  command->callback([&run, args] { run = [args] { return args->scene.empty() ? List() : PrintScene(*args); }; });
}

}  // namespace simrip
