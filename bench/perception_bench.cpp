// SimRip bench — perception on the head camera's 640x480 frames of the crowd scenario, one
// core: the whole vision pipeline per frame (background colours, skin, regions, features,
// colour models, 2-D Objecter, projection, the user's head and hand), and a frame's whole
// coupling to the mental model (vision plus the 3-D Objecter against a belief of the scene).
#include <benchmark/benchmark.h>

#include "perception/perception.hpp"
#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"
#include "robot/kinematics.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

//! Frames of the crowd scene settled on the table, and the sensed angles they were taken at.
struct CrowdFrames {
  std::vector<cv::Mat> images;
  JointVector angles;
  Eigen::Isometry3d X_WC;
  render::Intrinsics intrinsics;
  ArmModel arm;
  CrowdFrames() {
    auto crowd = MakeTabletopScenario("crowd", 1);
    arm = crowd->plant().config().arm;
    HeadCamera camera({}, arm, 1);
    intrinsics = camera.intrinsics();
    crowd->RunUntil(2.0);
    angles = crowd->sensors().joint_angles;
    X_WC = ForwardKinematics(arm, angles).X_WC;
    for (int i = 0; i < 8; ++i) images.push_back(camera.Capture(crowd->plant(), 0).image);  // noise differs
  }
};

const CrowdFrames& Frames() {
  static const CrowdFrames frames;
  return frames;
}

void BM_VisionSee(benchmark::State& state) {
  const CrowdFrames& frames = Frames();
  Vision vision(frames.intrinsics);
  std::size_t i = 0, objects = 0;
  for (auto _ : state) objects = vision.See(frames.images[i++ % frames.images.size()], frames.X_WC).objects.size();
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["percepts"] = static_cast<double>(objects);
}
BENCHMARK(BM_VisionSee)->Unit(benchmark::kMicrosecond);

void BM_PerceptionOnFrame(benchmark::State& state) {
  const CrowdFrames& frames = Frames();
  const WorldModel model;
  Perception perception(model, frames.arm, frames.intrinsics);
  World world(model);
  std::vector<Event> events;
  // Warm up until the model holds the scene, so the 3-D Objecter matches every frame.
  Tick tick = 1;
  for (; tick <= 100; ++tick) {
    TickInput input;
    if (tick % 10 == 1) perception.OnFrame(frames.images[tick % frames.images.size()], frames.angles, world.Save(), tick, input);
    world.Step(input, events);
  }
  const WorldState belief = world.Save();
  std::size_t i = 0;
  for (auto _ : state) {
    TickInput input;
    perception.OnFrame(frames.images[i++ % frames.images.size()], frames.angles, belief, tick, input);
    benchmark::DoNotOptimize(input.observations.data());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["objects"] = static_cast<double>(belief.objects.size());
}
BENCHMARK(BM_PerceptionOnFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
