// SimRip — the reach map (bench/run): a token at each point of a grid over the shared
// workspace, looked at, touched and grasped from above in the plant in lock-step, each act
// judged by the truth; prints the map, the shares by area and the failures' reasons.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "robot/arm_model.hpp"
#include "soak/reach_report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SimRip reach map: look, touch and grasp at every point of a grid, judged by the truth"};
  double x_min = simrip::kWorkspaceXMin, x_max = simrip::kWorkspaceXMax, y_max = simrip::kWorkspaceHalfY, step = 0.05;
  std::string folder;
  bool details = false;
  app.add_option("--x-min", x_min, "the grid's nearest x (m, table frame)");
  app.add_option("--x-max", x_max, "the grid's farthest x");
  app.add_option("--y-max", y_max, "the grid spans |y| up to this")->check(CLI::NonNegativeNumber);
  app.add_option("--step", step, "between grid points (m)")->check(CLI::PositiveNumber);
  app.add_option("--folder", folder, "where the episodes and truth files go (must exist)")->required()->check(CLI::ExistingDirectory);
  app.add_flag("--details", details, "print every point's failures to stderr as it is mapped");
  CLI11_PARSE(app, argc, argv);
  std::vector<simrip::ReachPoint> points;
  for (const Eigen::Vector2d& at : simrip::ReachGrid(x_min, x_max, y_max, step)) {
    points.push_back(simrip::MapReachAt(at, folder));
    const simrip::ReachPoint& p = points.back();
    if (details && !simrip::Reached(p)) {
      std::cerr << "(" << at.x() << ", " << at.y() << "): look " << (p.look.ok ? "ok" : p.look.why) << "; touch "
                << (p.touch.ok ? "ok" : p.touch.why) << "; grasp " << (p.grasp.ok ? "ok" : p.grasp.why) << "\n";
    }
  }
  std::cout << simrip::FormatReachMap(points);
  return 0;
}
