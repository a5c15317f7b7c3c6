// SimRip — the full soak (bench/run): random tabletops in lock-step, each given a seeded
// stream of commands over /v1/commands, every one measured against the truth; prints the
// measures docs/BENCHMARKS.md keeps.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "soak/soak_report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SimRip soak: seeded random tabletops and commands, scored against the truth"};
  int seeds = 10;
  int commands = 100;
  std::uint64_t first_seed = 1;
  std::string folder;
  bool details = false;
  bool workspace = false;
  app.add_option("--seeds", seeds, "how many tabletops")->check(CLI::PositiveNumber);
  app.add_option("--commands", commands, "commands per tabletop")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", first_seed, "the first tabletop's seed; the others follow it");
  app.add_option("--folder", folder, "where the episodes and truth files go (must exist)")->required()->check(CLI::ExistingDirectory);
  app.add_flag("--details", details, "print every command and the model's state after it to stderr");
  app.add_flag("--workspace", workspace,
               "lay the tokens, and put them, over the whole workspace the arm is built for (x -0.40..0.20, "
               "|y| <= 0.45), not the middle of the robot's half");
  CLI11_PARSE(app, argc, argv);
  std::vector<simrip::SoakRun> runs;
  for (int i = 0; i < seeds; ++i) {
    runs.push_back(simrip::RunSoak(first_seed + i, commands, folder,
                                   workspace ? simrip::WorkspaceSpread() : simrip::TabletopSpread{}));
    std::cerr << "seed " << first_seed + i << ": " << runs.back().tokens << " tokens, done\n";
    for (std::size_t c = 0; details && c < runs.back().commands.size(); ++c) {
      const simrip::CommandRecord& r = runs.back().commands[c];
      std::cerr << "  #" << c + 1 << " " << r.body << " -> " << r.answer << (r.right ? "" : " WRONG: " + r.why)
                << " | on table " << r.on_table << ", matched " << r.matched << ", ghosts " << r.ghosts << " (" << r.awaiting_look << " awaiting a look)"
                << ", switches " << r.switches << ", wrongly gone " << r.wrongly_gone
                << ", renewed " << r.renewed << "\n";
    }
  }
  std::cout << simrip::FormatSummary(simrip::Summarize(runs));
  return 0;
}
