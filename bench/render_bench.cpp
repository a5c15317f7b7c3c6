// SimRip bench — one rendered frame of a full tabletop (table, 20 balls and blocks, the 7-link
// arm and its head box, the floor), at 320x240 and 640x480, from the user's eyes and from
// straight above the table. Targets, one core: 5 ms and 15 ms per frame.
#include <array>
#include <cmath>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "render/render.hpp"

namespace simrip::render {
namespace {

Drawing Tabletop() {
  Drawing drawing;
  drawing.background = {40, 44, 52};
  drawing.floor = Floor{-0.75, {90, 80, 70}};
  drawing.light = Light{Eigen::Vector3d(0.3, 0.4, 1.0), 0.3};
  drawing.primitives.push_back(MakeTable({0.9, 1.2, 0.05}, {180, 150, 110}));
  const std::array<Rgb, 5> colors{{{220, 40, 40}, {40, 90, 220}, {40, 180, 60}, {230, 200, 40}, {200, 200, 200}}};
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d spot(-0.3 + 0.15 * (i % 5), -0.45 + 0.3 * (i / 5), 0.0);
    if (i % 2 == 0) {
      drawing.primitives.push_back({Sphere{spot + Eigen::Vector3d(0, 0, 0.03), 0.03}, colors[i % 5]});
    } else {
      Box block;
      block.X_WP.translation() = spot + Eigen::Vector3d(0, 0, 0.025);
      block.X_WP.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      block.size = {0.05, 0.05, 0.05};
      drawing.primitives.push_back({block, colors[(i + 2) % 5]});
    }
  }
  // The arm bent toward the table, joints alternating yaw and pitch as in world/kinematics.
  const std::array<double, 7> lengths{0.12, 0.25, 0.22, 0.08, 0.10, 0.06, 0.04};
  const std::array<double, 7> angles{0.3, 0.7, 0.9, 0.2, 0.6, 0.1, 0.0};
  Eigen::Isometry3d X_WJ = Eigen::Isometry3d::Identity();
  X_WJ.translation() = Eigen::Vector3d(-0.6, 0.0, 0.0);
  for (int i = 0; i < 7; ++i) {
    const Eigen::Vector3d axis = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    X_WJ.rotate(Eigen::AngleAxisd(angles[i], axis));
    Cylinder link;
    link.X_WP = X_WJ * Eigen::Translation3d(0, 0, lengths[i] / 2.0);
    link.radius = 0.03;
    link.length = lengths[i];
    drawing.primitives.push_back({link, {120, 120, 130}});
    X_WJ.translate(Eigen::Vector3d(0, 0, lengths[i]));
  }
  Box head;
  head.X_WP = X_WJ * Eigen::Translation3d(0, 0, 0.04);
  head.size = {0.10, 0.14, 0.08};
  drawing.primitives.push_back({head, {60, 60, 70}});
  return drawing;
}

Camera View(int width, int view) {
  Camera camera;
  camera.intrinsics = IntrinsicsFromHorizontalFov(width, width * 3 / 4, 60.0 * M_PI / 180.0);
  camera.X_WC = view == 0 ? LookAt({1.1, 0.15, 0.55}, {-0.15, 0.0, 0.1}).value()  // the user's eyes
                          : LookAt({0.0, 0.0, 1.3}, {0.0, 0.0, 0.0}).value();     // above the table
  return camera;
}

void Count(benchmark::State& state, const Drawing& drawing, const Camera& camera) {
  const cv::Mat ids = RenderWithIds(drawing, camera).value().ids;
  state.counters["primitives"] = static_cast<double>(drawing.primitives.size());
  state.counters["covered"] = static_cast<double>(cv::countNonZero(ids >= 0)) / static_cast<double>(ids.total());
  state.counters["Mpx_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * ids.total() / 1e6, benchmark::Counter::kIsRate);
}

//! A simulated camera's loop: one Rendering drawn into frame after frame.
//! Args: image width (height is 3/4 of it), view (0 the user's eyes, 1 above the table).
static void BM_RenderInto(benchmark::State& state) {
  const Drawing drawing = Tabletop();
  const Camera camera = View(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Rendering frame;
  for (auto _ : state) {
    RenderInto(drawing, camera, frame).value();
    benchmark::DoNotOptimize(frame.image.data);
  }
  Count(state, drawing, camera);
}
BENCHMARK(BM_RenderInto)->ArgsProduct({{320, 640}, {0, 1}})->Unit(benchmark::kMillisecond);

//! One-off renders: fresh images every frame, so page faults on new memory are in the figure.
static void BM_Render(benchmark::State& state) {
  const Drawing drawing = Tabletop();
  const Camera camera = View(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    cv::Mat image = Render(drawing, camera).value();
    benchmark::DoNotOptimize(image.data);
  }
  Count(state, drawing, camera);
}
BENCHMARK(BM_Render)->ArgsProduct({{320, 640}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace simrip::render

BENCHMARK_MAIN();
