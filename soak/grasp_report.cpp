#include "soak/grasp_report.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

namespace simrip {
namespace {

struct Band {
  std::string name;
  std::function<bool(const GraspTrial&)> holds;
};

std::vector<Band> Bands() {
  std::vector<Band> bands{{"all", [](const GraspTrial&) { return true; }}};
  for (const bool ball : {false, true}) {
    for (int cm = 3; cm < 6; ++cm) {
      bands.push_back({std::string(ball ? "balls " : "blocks ") + std::to_string(cm) + "-" + std::to_string(cm + 1) + " cm",
                       [ball, cm](const GraspTrial& t) { return t.ball == ball && std::floor(t.size * 100.0) == cm; }});
    }
  }
  return bands;
}

std::string WhyWrong(const GraspTrial& t) {
  if (!t.failed.empty()) return t.failed;
  if (!t.held) return "not up between the fingers after the lift";
  if (t.dropped) return "dropped while carried";
  char text[64];
  std::snprintf(text, sizeof text, "came to rest %.1f cm from where it was put", t.landed_off * 100.0);
  return text;
}

}  // namespace

std::string FormatGraspReport(const std::vector<std::pair<std::uint64_t, GraspTrial>>& trials) {
  std::string text = "| tokens | trials | right | a procedure failed | not held | dropped while carried |\n|---|---|---|---|---|---|\n";
  for (const Band& band : Bands()) {
    int count = 0, right = 0, failed = 0, unheld = 0, dropped = 0;
    for (const auto& [seed, t] : trials) {
      if (!band.holds(t)) continue;
      ++count;
      right += t.right();
      failed += !t.failed.empty();
      unheld += t.failed.empty() && !t.held;
      dropped += t.dropped;
    }
    char row[160];
    std::snprintf(row, sizeof row, "| %s | %d | %d (%.1f%%) | %d | %d | %d |\n", band.name.c_str(), count, right,
                  count > 0 ? 100.0 * right / count : 0.0, failed, unheld, dropped);
    text += row;
  }
  for (const auto& [seed, t] : trials) {
    if (t.right()) continue;
    char what[160];
    std::snprintf(what, sizeof what, "table %llu: a %.1f cm %s of %.2f kg at (%.2f, %.2f), put at (%.2f, %.2f): ",
                  static_cast<unsigned long long>(seed), t.size * 100.0, t.ball ? "ball" : "block", t.mass, t.at.x(), t.at.y(),
                  t.to.x(), t.to.y());
    text += what + WhyWrong(t) + "\n";
  }
  return text;
}

}  // namespace simrip
