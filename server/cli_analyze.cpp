// SimRip — `simrip analyze` (being built).
#include "server/cli_commands.hpp"

namespace simrip {

void AddAnalyzeCommand(CLI::App&, CommandRun&) {}

}  // namespace simrip
