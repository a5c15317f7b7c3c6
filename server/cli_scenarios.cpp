// SimRip — `simrip scenarios`: the built-in scenarios, one per line.
#include <iomanip>
#include <iostream>

#include "server/cli_commands.hpp"
#include "recorder/scenario_catalog.hpp"

namespace simrip {

void AddScenariosCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand("scenarios", "List the built-in scenarios: name and description");
  command->callback([&run] {
    run = [] {
      for (const CatalogEntry& entry : ScenarioCatalog()) {
        std::cout << std::left << std::setw(14) << entry.info.name << " " << entry.info.description << "\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace simrip
