// SimRip — the `simrip` subcommands (the README's command line). Each Add* registers one
// subcommand on `app` and, when it is chosen, sets `run` to the work it does.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace simrip {

//! Exit statuses of the contract: 0 success, 1 failure, 2 bad usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

using CommandRun = std::function<int()>;

void AddScenariosCommand(CLI::App& app, CommandRun& run);
void AddRecordCommand(CLI::App& app, CommandRun& run);
void AddServeCommand(CLI::App& app, CommandRun& run);
void AddDemoCommand(CLI::App& app, CommandRun& run);
void AddIngestCommand(CLI::App& app, CommandRun& run);
void AddAnalyzeCommand(CLI::App& app, CommandRun& run);
//! `say` and `chat`: the language-grounding client, over a running server's HTTP API.
void AddLanguageCommands(CLI::App& app, CommandRun& run);

}  // namespace simrip
