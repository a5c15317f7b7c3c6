// SimRip — the `simrip` executable: parses the command line and runs one subcommand.
#include <iostream>

#include "app/cli_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SimRip: the episodic memory of a tabletop robot"};
  app.require_subcommand(1, 1);
  simrip::CommandRun run;
  simrip::AddScenariosCommand(app, run);
  simrip::AddRecordCommand(app, run);
  simrip::AddServeCommand(app, run);
  simrip::AddDemoCommand(app, run);
  simrip::AddIngestCommand(app, run);
  simrip::AddAnalyzeCommand(app, run);
  simrip::AddLanguageCommands(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return simrip::kExitUsage;
  }
  try {
    return run();
  } catch (const std::exception& failure) {
    std::cerr << "simrip: " << failure.what() << "\n";
    return simrip::kExitFailure;
  }
}
