// SimRip bench — sensing on one 640x480 head-camera frame of the settled `crowd` tabletop, one
// core: the bare OpenCV ceiling (Lab conversion, difference from the background mean,
// threshold, BBDT labelling) against SimRip's chain (Lab, per-pixel Mahalanobis segmentation,
// regions, features with colour moments and shape), alone and with the 2-D Objecter; and the
// Objecter's own per-frame cost on the crowd's regions.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "plant/scenarios/tabletop_scenarios.hpp"
#include "sensing/background_model.hpp"
#include "sensing/objecter_2d.hpp"
#include "sensing/region_features.hpp"

namespace simrip {
namespace {

struct CrowdFrame {
  cv::Mat bgr;
  sensing::BackgroundModel background;
};

//! The background learned from the bare table at the crowd's watch pose, and a crowd frame.
const CrowdFrame& Frame() {
  static const CrowdFrame frame = [] {
    cv::setNumThreads(1);
    auto crowd = MakeTabletopScenario("crowd", 1);
    crowd->RunUntil(3.0);
    PlantConfig config;
    config.initial_angles = crowd->plant().config().initial_angles;
    const Plant empty(config);
    HeadCamera camera({}, config.arm, 1);
    CrowdFrame f;
    for (int i = 0; i < 20; ++i) f.background.Learn(sensing::ToLab(camera.Capture(empty, 0).image));
    f.bgr = camera.Capture(crowd->plant(), 0).image;
    return f;
  }();
  return frame;
}

static void BM_BareThresholdCcl(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  cv::Mat mean8;
  f.background.mean().convertTo(mean8, CV_8UC3);
  cv::Mat lab, diff, grey, mask, labels, stats, centroids;
  int n = 0;
  for (auto _ : state) {
    cv::cvtColor(f.bgr, lab, cv::COLOR_BGR2Lab);
    cv::absdiff(lab, mean8, diff);
    cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, mask, 12, 255, cv::THRESH_BINARY);
    n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S, cv::CCL_BBDT);
    benchmark::DoNotOptimize(n);
  }
  state.counters["components"] = n;
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareThresholdCcl)->Unit(benchmark::kMicrosecond);

static void BM_SensingRegionsAndFeatures(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  cv::Mat mask, labels;
  std::size_t regions = 0;
  for (auto _ : state) {
    const cv::Mat lab = sensing::ToLab(f.bgr);
    f.background.Segment(lab, mask);
    const auto features = sensing::DescribeRegions(lab, labels, sensing::FindRegions(mask, 50, labels));
    regions = features.size();
    benchmark::DoNotOptimize(features.data());
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SensingRegionsAndFeatures)->Unit(benchmark::kMicrosecond);

//! The crowd frame's region features, computed once.
const std::vector<sensing::RegionFeatures>& CrowdRegions() {
  static const std::vector<sensing::RegionFeatures> regions = [] {
    const CrowdFrame& f = Frame();
    cv::Mat mask, labels;
    const cv::Mat lab = sensing::ToLab(f.bgr);
    f.background.Segment(lab, mask);
    return sensing::DescribeRegions(lab, labels, sensing::FindRegions(mask, 50, labels));
  }();
  return regions;
}

//! One Objecter frame on a database that already holds the crowd: every region matched.
static void BM_Objecter2dFrame(benchmark::State& state) {
  const auto& regions = CrowdRegions();
  sensing::Objecter objecter;
  objecter.Update(regions);
  for (auto _ : state) {
    const auto update = objecter.Update(regions);
    benchmark::DoNotOptimize(update.ids.data());
  }
  state.counters["regions"] = static_cast<double>(regions.size());
  state.counters["objects"] = static_cast<double>(objecter.objects().size());
}
BENCHMARK(BM_Objecter2dFrame)->Unit(benchmark::kMicrosecond);

static void BM_SensingWithObjecter(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  cv::Mat mask, labels;
  sensing::Objecter objecter;
  for (auto _ : state) {
    const cv::Mat lab = sensing::ToLab(f.bgr);
    f.background.Segment(lab, mask);
    const auto update = objecter.Update(sensing::DescribeRegions(lab, labels, sensing::FindRegions(mask, 50, labels)));
    benchmark::DoNotOptimize(update.ids.data());
  }
  state.counters["objects"] = static_cast<double>(objecter.objects().size());
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SensingWithObjecter)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
