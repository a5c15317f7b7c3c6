// SimRip bench — GET /v1/render's work but the state lookup: the mental model of a tabletop
// (20 balls and blocks, the self-image, the user's head) drawn from each viewer and encoded as
// PNG at 320x240, the target being 10 ms per request; then the PNG encoding alone with OpenCV's
// defaults (level -1) and at each zlib level, which is why query/mental_drawing.cpp names none.
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include "query/mental_drawing.hpp"
#include "render/render.hpp"

namespace simrip {
namespace {

WorldState Tabletop() {
  WorldState state;
  const std::array<std::array<std::uint8_t, 3>, 5> colours{
      {{220, 40, 40}, {40, 90, 220}, {40, 180, 60}, {230, 200, 40}, {200, 200, 200}}};
  for (int i = 0; i < 20; ++i) {
    ObjectState object;
    object.id = static_cast<ObjectId>(i + 1);
    object.properties.shape = i % 2 == 0 ? Shape::kBall : Shape::kBlock;
    object.properties.radius = 0.03;
    object.properties.size = {0.05, 0.05, 0.05};
    object.properties.color = {"c", colours[i % 5]};
    object.status = i % 4 == 3 ? ObjectStatus::kOutOfView : ObjectStatus::kVisible;
    object.body.position = {-0.3 + 0.15 * (i % 5), -0.45 + 0.3 * (i / 5), 0.03};
    state.objects.push_back(object);
  }
  RobotReading reading;
  reading.joints = {0.3f, 0.7f, 0.9f, 0.2f, 0.6f, 0.1f, 0.0f};
  state.robot = reading;
  state.user_head = Vec3{0.8, 0.1, 0.45};
  return state;
}

void BM_RenderViewPng(benchmark::State& bench) {
  const WorldState state = Tabletop();
  const WorldModel model;
  ViewSpec view;
  view.viewer.kind = static_cast<ViewerKind>(bench.range(0));
  view.viewer.eye_W = {1.0, -0.8, 0.7};
  view.viewer.object = 1;  // kObject: from o1 looking at the table centre
  std::size_t bytes = 0;
  for (auto _ : bench) {
    auto png = RenderViewPng(state, model, view);
    bytes = png->size();
    benchmark::DoNotOptimize(png);
  }
  bench.counters["png_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_RenderViewPng)
    ->ArgName("viewer")
    ->Arg(static_cast<int>(ViewerKind::kRobot))
    ->Arg(static_cast<int>(ViewerKind::kUser))
    ->Arg(static_cast<int>(ViewerKind::kTop))
    ->Arg(static_cast<int>(ViewerKind::kEye))
    ->Arg(static_cast<int>(ViewerKind::kObject))
    ->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& bench) {
  const WorldState state = Tabletop();
  const WorldModel model;
  ViewSpec view;
  view.viewer.kind = ViewerKind::kUser;
  const cv::Mat image = render::Render(MentalDrawing(state, model, false), *ViewCamera(state, model, view)).value();
  // Level -1 is OpenCV's default, which RenderViewPng uses: no parameters at all.
  std::vector<int> params;
  if (bench.range(0) >= 0) params = {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(bench.range(0))};
  std::vector<unsigned char> png;
  for (auto _ : bench) {
    cv::imencode(".png", image, png, params);
    benchmark::DoNotOptimize(png);
  }
  bench.counters["png_bytes"] = static_cast<double>(png.size());
}
BENCHMARK(BM_EncodePng)->ArgName("level")->DenseRange(-1, 9)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
