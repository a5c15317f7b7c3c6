// SimRip — grasp success over the shared workspace (bench/run): the soak's tokens grasped,
// carried and put down in the plant on seeded tables, judged by the truth, by shape and size.
#include <iostream>

#include <CLI/CLI.hpp>

#include "soak/grasp_report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SimRip grasps: 3-6 cm balls and blocks anywhere in the workspace, grasped, carried and put"};
  int tables = 300;
  std::uint64_t first = 1;
  app.add_option("--tables", tables, "trials, one token each")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", first, "the first table's seed; the others follow it");
  CLI11_PARSE(app, argc, argv);
  std::vector<std::pair<std::uint64_t, simrip::GraspTrial>> trials;
  for (int i = 0; i < tables; ++i) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
    trials.emplace_back(seed, simrip::RunGraspTrial(seed));
  }
  std::cout << simrip::FormatGraspReport(trials);
  return 0;
}
