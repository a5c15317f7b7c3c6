// SimRip — placement by relation (bench/run): each placement of /v1/commands tried on seeded
// tables in the plant and judged on the settled truth; prints right, refused, failed, the
// rule's error median and p95, and the put's time, per relation.
#include <iostream>

#include <CLI/CLI.hpp>

#include "soak/placement_report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SimRip placements: every relation tried on seeded tables, judged by the truth"};
  int tables = 50;
  std::uint64_t first = 1;
  app.add_option("--tables", tables, "tables (trials) per relation")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", first, "the first table's seed; the others follow it");
  CLI11_PARSE(app, argc, argv);
  std::vector<simrip::RelationTrials> relations;
  for (std::size_t p = 1; p < simrip::kPlacementNames.size(); ++p) {  // every placement but place
    simrip::RelationTrials relation{static_cast<simrip::Placement>(p), {}};
    for (int i = 0; i < tables; ++i) {
      const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
      relation.trials.emplace_back(seed, simrip::RunPlacementTrial(relation.placement, seed));
    }
    relations.push_back(std::move(relation));
  }
  std::cout << simrip::FormatPlacementReport(relations);
  return 0;
}
