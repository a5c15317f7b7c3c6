// SimRip bench — the plant's sensors: one head-camera frame of the `crowd` tabletop (20 tokens,
// the arm, the user) rendered from the true scene with pixel noise, at two image sizes, on one
// thread and (the third argument) on two.
#include <benchmark/benchmark.h>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"

namespace simrip {
namespace {

static void BM_HeadCameraFrameCrowd(benchmark::State& state) {
  auto crowd = MakeTabletopScenario("crowd", 1);
  for (int i = 0; i < 200; ++i) crowd->Step();  // past the layout's settling
  HeadCameraConfig config;
  config.width = static_cast<int>(state.range(0));
  config.height = static_cast<int>(state.range(1));
  config.threads = static_cast<int>(state.range(2));
  HeadCamera camera(config, crowd->plant().config().arm, 1);
  for (auto _ : state) {
    CameraFrame frame = camera.Capture(crowd->plant(), 0);
    benchmark::DoNotOptimize(frame.image.data);
  }
}
// Real time: with two threads the helper's CPU time is not the calling thread's.
BENCHMARK(BM_HeadCameraFrameCrowd)
    ->Args({320, 240, 1})
    ->Args({640, 480, 1})
    ->Args({640, 480, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
