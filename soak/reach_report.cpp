#include "soak/reach_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "soak/quantile.hpp"

namespace simrip {
namespace {

struct Area {
  const char* name;
  std::function<bool(const Eigen::Vector2d&)> contains;
};

const std::vector<Area>& Areas() {
  static const std::vector<Area> areas{
      {"all", [](const Eigen::Vector2d&) { return true; }},
      {"robot's half, x < 0", [](const Eigen::Vector2d& p) { return p.x() < -1e-9; }},
      {"  |y| <= 0.25", [](const Eigen::Vector2d& p) { return p.x() < -1e-9 && std::abs(p.y()) <= 0.25 + 1e-9; }},
      {"  |y| > 0.25", [](const Eigen::Vector2d& p) { return p.x() < -1e-9 && std::abs(p.y()) > 0.25 + 1e-9; }},
      {"middle, x >= 0", [](const Eigen::Vector2d& p) { return p.x() >= -1e-9; }},
      {"  |y| <= 0.25", [](const Eigen::Vector2d& p) { return p.x() >= -1e-9 && std::abs(p.y()) <= 0.25 + 1e-9; }},
      {"  |y| > 0.25", [](const Eigen::Vector2d& p) { return p.x() >= -1e-9 && std::abs(p.y()) > 0.25 + 1e-9; }},
  };
  return areas;
}

std::string Percent(int part, int whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%5.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return text;
}

//! A reason with its numbers as '#', so like failures count together.
std::string Kind(const std::string& why) {
  std::string kind;
  for (std::size_t i = 0; i < why.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(why[i]));
    if (!digit) {
      kind += why[i];
      continue;
    }
    while (i + 1 < why.size() && (std::isdigit(static_cast<unsigned char>(why[i + 1])) || why[i + 1] == '.')) ++i;
    kind += '#';
  }
  return kind;
}

void DrawGrid(std::ostringstream& out, const std::vector<ReachPoint>& points) {
  out << "map (one row per x, y rising to the right; L look, T touch, G grasp, . failed)\n";
  double row_x = std::nan("");
  for (const ReachPoint& p : points) {
    if (p.at.x() != row_x) {
      if (!std::isnan(row_x)) out << "\n";
      char label[24];
      std::snprintf(label, sizeof label, "x=%+.2f ", p.at.x());
      out << label;
      row_x = p.at.x();
    }
    out << (p.look.ok ? 'L' : '.') << (p.touch.ok ? 'T' : '.') << (p.grasp.ok ? 'G' : '.') << ' ';
  }
  out << "\n";
}

}  // namespace

bool Reached(const ReachPoint& point) { return point.look.ok && point.touch.ok && point.grasp.ok; }

std::string FormatReachMap(const std::vector<ReachPoint>& points) {
  std::ostringstream out;
  DrawGrid(out, points);
  out << "\n| area | points | look | touch | grasp | all three |\n|---|---|---|---|---|---|\n";
  for (const Area& area : Areas()) {
    int n = 0, look = 0, touch = 0, grasp = 0, all = 0;
    for (const ReachPoint& p : points) {
      if (!area.contains(p.at)) continue;
      ++n;
      look += p.look.ok;
      touch += p.touch.ok;
      grasp += p.grasp.ok;
      all += Reached(p);
    }
    out << "| " << area.name << " | " << n << " | " << Percent(look, n) << " | " << Percent(touch, n) << " | "
        << Percent(grasp, n) << " | " << Percent(all, n) << " |\n";
  }
  std::map<std::string, int> reasons;
  std::vector<double> touch_seconds, grasp_seconds, look_seconds;
  for (const ReachPoint& p : points) {
    for (const auto& [act, outcome] : {std::pair{"look", &p.look}, {"touch", &p.touch}, {"grasp", &p.grasp}}) {
      if (!outcome->ok) ++reasons[std::string(act) + ": " + Kind(outcome->why)];
    }
    if (p.look.ok) look_seconds.push_back(p.look.seconds);
    if (p.touch.ok) touch_seconds.push_back(p.touch.seconds);
    if (p.grasp.ok) grasp_seconds.push_back(p.grasp.seconds);
  }
  out << "\nfailures by reason\n";
  for (const auto& [reason, count] : reasons) out << "  " << count << "  " << reason << "\n";
  char times[200];
  std::snprintf(times, sizeof times,
                "\nepisode seconds per procedure, median / p95: look %.2f / %.2f, touch %.2f / %.2f, grasp %.2f / %.2f\n",
                Quantile(look_seconds, 0.5), Quantile(look_seconds, 0.95), Quantile(touch_seconds, 0.5),
                Quantile(touch_seconds, 0.95), Quantile(grasp_seconds, 0.5), Quantile(grasp_seconds, 0.95));
  out << times;
  return out.str();
}

}  // namespace simrip
