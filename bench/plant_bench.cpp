// SimRip bench — the plant's sensors: one head-camera frame of the `crowd` tabletop (20 tokens,
// the arm, the user) rendered from the true scene with pixel noise under the room's light (hard
// shadows), at two image sizes, on one thread and (the third argument) on two; and at 640x480
// without shadows, with hard ones and with soft ones.
#include <algorithm>

#include <benchmark/benchmark.h>

#include "plant/head_camera.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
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
//! The same frame under the room's light without shadows (-1), with hard ones (0) or soft ones
//! (milliradians of the light's angular radius), on one thread.
static void BM_HeadCameraFrameCrowdShadows(benchmark::State& state) {
  Scene scene = CrowdScene(1);
  scene.light.casts_shadows = state.range(0) >= 0;
  scene.light.softness = static_cast<double>(std::max<std::int64_t>(0, state.range(0))) / 1000.0;
  TabletopScenario crowd(scene, 1);
  for (int i = 0; i < 200; ++i) crowd.Step();
  HeadCamera camera({}, crowd.plant().config().arm, 1);
  for (auto _ : state) {
    CameraFrame frame = camera.Capture(crowd.plant(), 0);
    benchmark::DoNotOptimize(frame.image.data);
  }
}
BENCHMARK(BM_HeadCameraFrameCrowdShadows)->Arg(-1)->Arg(0)->Arg(50)->UseRealTime()->Unit(benchmark::kMillisecond);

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
