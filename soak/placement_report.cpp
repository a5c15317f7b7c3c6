#include "soak/placement_report.hpp"

#include <cstdio>

#include "soak/quantile.hpp"

namespace simrip {
namespace {

std::string Row(const RelationTrials& relation) {
  int right = 0, refused = 0, failed = 0, broken = 0, struck = 0;
  std::vector<double> errors, seconds;
  for (const auto& [seed, trial] : relation.trials) {
    right += trial.right();
    refused += !trial.refused.empty();
    failed += !trial.failed.empty();
    const bool set_down = trial.refused.empty() && trial.failed.empty();
    broken += set_down && !trial.verdict.right;
    struck += !trial.strikes.empty();
    if (set_down) {
      errors.push_back(trial.verdict.error);
      seconds.push_back(trial.put_seconds);
    }
  }
  char text[256];
  std::snprintf(text, sizeof text, "| %s | %zu | %d | %d | %d | %d | %d | %.1f / %.1f | %.2f |\n",
                std::string(PlacementName(relation.placement)).c_str(), relation.trials.size(), right, refused, failed,
                broken, struck, Quantile(errors, 0.5) * 1000.0, Quantile(errors, 0.95) * 1000.0, Quantile(seconds, 0.5));
  return text;
}

std::string WhyWrong(const PlacementTrial& trial) {
  if (!trial.refused.empty()) return "refused: " + trial.refused;
  if (!trial.failed.empty()) return "failed: " + trial.failed;
  if (!trial.verdict.right) return "rule: " + trial.verdict.why;
  return trial.strikes.front();
}

}  // namespace

std::string FormatPlacementReport(const std::vector<RelationTrials>& relations) {
  std::string text =
      "| relation | trials | right | refused | failed | rule broken | struck another | error median / p95 (mm) | put, median s |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const RelationTrials& relation : relations) text += Row(relation);
  text += "\nerror: beside, |gap - 2 cm|; on and between, off centre; away from, short of 15 cm further; "
          "the other side, off the mirror image\n";
  for (const RelationTrials& relation : relations) {
    for (const auto& [seed, trial] : relation.trials) {
      if (trial.right()) continue;
      text += std::string(PlacementName(relation.placement)) + ", table " + std::to_string(seed) + ": " + WhyWrong(trial) + "\n";
    }
  }
  return text;
}

}  // namespace simrip
