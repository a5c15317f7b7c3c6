// SimRip bench — sensing on one 640x480 head-camera frame of the settled `crowd` tabletop, one
// core: the bare OpenCV ceiling (Lab conversion, difference from the table's mean colour,
// threshold, BBDT labelling) against SimRip's chain (Lab, background colour Gaussians by lookup
// table, regions cut by colour, features with colour moments and shape), alone and with the
// 2-D Objecter; the cut by colour alone, on the same regions; the
// background's segmentation and learning alone; the Objecter's own cost on the crowd's regions;
// and the skin mask (5x5 mean, then the skin Gaussian) against cv::blur plus the per-pixel
// Mahalanobis test it replaced, and cv::blur alone; OpenCV's face cascade.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"
#include "sensing/background_colours.hpp"
#include "sensing/colour_split.hpp"
#include "sensing/face_detector.hpp"
#include "sensing/objecter_2d.hpp"
#include "sensing/region_features.hpp"
#include "sensing/user_head.hpp"

namespace simrip {
namespace {

struct CrowdFrame {
  cv::Mat bgr;
  sensing::BackgroundColours background;
};

//! The background colours learned from the crowd's first frame, tokens and all, and the crowd
//! frame once settled.
const CrowdFrame& Frame() {
  static const CrowdFrame frame = [] {
    cv::setNumThreads(1);
    auto crowd = MakeTabletopScenario("crowd", 1);
    HeadCamera camera({}, crowd->plant().config().arm, 1);
    CrowdFrame f;
    f.background.Learn(sensing::ToLab(camera.Capture(crowd->plant(), 0).image));
    crowd->RunUntil(3.0);
    f.bgr = camera.Capture(crowd->plant(), 0).image;
    return f;
  }();
  return frame;
}

static void BM_BareThresholdCcl(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  // A frame-sized image of the largest background colour (the table's), so the ceiling does the
  // same per-pixel work as a difference from a per-pixel mean.
  const cv::Vec3d table = f.background.gaussians().front().mean;
  const cv::Mat mean8(f.bgr.size(), CV_8UC3, cv::Scalar(table[0], table[1], table[2]));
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
    const auto found = sensing::SplitByColour(lab, labels, sensing::FindRegions(mask, 50, labels), 50);
    const auto features = sensing::DescribeRegions(lab, labels, found);
    regions = features.size();
    benchmark::DoNotOptimize(features.data());
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SensingRegionsAndFeatures)->Unit(benchmark::kMicrosecond);

//! The cut by colour alone over the crowd's regions (none of which it cuts: the tokens lie
//! apart), each pass on a fresh copy of the label image.
static void BM_ColourSplit(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  const cv::Mat lab = sensing::ToLab(f.bgr);
  cv::Mat mask, found_labels, labels;
  f.background.Segment(lab, mask);
  const auto found = sensing::FindRegions(mask, 50, found_labels);
  for (auto _ : state) {
    found_labels.copyTo(labels);
    const auto parts = sensing::SplitByColour(lab, labels, found, 50);
    benchmark::DoNotOptimize(parts.data());
  }
  state.counters["regions"] = static_cast<double>(found.size());
}
BENCHMARK(BM_ColourSplit)->Unit(benchmark::kMicrosecond);

//! The background segmentation alone: one lookup per pixel.
static void BM_BackgroundColoursSegment(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  const cv::Mat lab = sensing::ToLab(f.bgr);
  cv::Mat mask;
  for (auto _ : state) {
    f.background.Segment(lab, mask);
    benchmark::DoNotOptimize(mask.data);
  }
  state.counters["foreground"] = cv::countNonZero(mask);
}
BENCHMARK(BM_BackgroundColoursSegment)->Unit(benchmark::kMicrosecond);

//! Learning from one frame: sampling, the mode search, the fits and the lookup table; with the
//! argument 1, shadows of the background marked as background too.
static void BM_BackgroundColoursLearn(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  const cv::Mat lab = sensing::ToLab(f.bgr);
  sensing::BackgroundColoursConfig config;
  config.shadows_are_background = state.range(0) != 0;
  for (auto _ : state) {
    sensing::BackgroundColours model(config);
    model.Learn(lab);
    benchmark::DoNotOptimize(model.lookup().data());
  }
  state.counters["gaussians"] = static_cast<double>(f.background.gaussians().size());
}
BENCHMARK(BM_BackgroundColoursLearn)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

//! OpenCV's Haar face cascade over the crowd's 640x480 frame, as `--head-detector face` runs it.
static void BM_FaceDetector(benchmark::State& state) {
  const CrowdFrame& f = Frame();
  sensing::FaceDetector detector;
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const render::Intrinsics k = render::IntrinsicsFromHorizontalFov(640, 480, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(detector.Find(f.bgr, k, X_WC));
}
BENCHMARK(BM_FaceDetector)->Unit(benchmark::kMillisecond);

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
    const auto found = sensing::SplitByColour(lab, labels, sensing::FindRegions(mask, 50, labels), 50);
    const auto update = objecter.Update(sensing::DescribeRegions(lab, labels, found));
    benchmark::DoNotOptimize(update.ids.data());
  }
  state.counters["objects"] = static_cast<double>(objecter.objects().size());
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SensingWithObjecter)->Unit(benchmark::kMicrosecond);

//! The skin mask as SkinMask computed it before its lookup table: cv::blur, then the squared
//! Mahalanobis distance of every pixel in double precision.
cv::Mat PerPixelSkinMask(const cv::Mat& lab, const sensing::UserHeadConfig& config) {
  cv::Mat smooth;
  cv::blur(lab, smooth, cv::Size(config.smoothing, config.smoothing));
  cv::Mat mask(lab.size(), CV_8UC1);
  for (int r = 0; r < smooth.rows; ++r) {
    const auto* x = smooth.ptr<cv::Vec3b>(r);
    auto* m = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < smooth.cols; ++c) {
      m[c] = config.skin.DistanceSquared(cv::Vec3d(x[c][0], x[c][1], x[c][2])) < config.max_distance_squared ? 255 : 0;
    }
  }
  return mask;
}

static void BM_SkinMask(benchmark::State& state) {
  const cv::Mat lab = sensing::ToLab(Frame().bgr);
  const sensing::UserHeadConfig config;
  const cv::Mat reference = PerPixelSkinMask(lab, config);
  for (auto _ : state) {
    const cv::Mat mask = sensing::SkinMask(lab, config);
    benchmark::DoNotOptimize(mask.data);
  }
  state.counters["differing_px"] = cv::countNonZero(sensing::SkinMask(lab, config) != reference);
  state.counters["skin_px"] = cv::countNonZero(reference);
}
BENCHMARK(BM_SkinMask)->Unit(benchmark::kMicrosecond);

static void BM_SkinMaskPerPixelMahalanobis(benchmark::State& state) {
  const cv::Mat lab = sensing::ToLab(Frame().bgr);
  const sensing::UserHeadConfig config;
  for (auto _ : state) {
    const cv::Mat mask = PerPixelSkinMask(lab, config);
    benchmark::DoNotOptimize(mask.data);
  }
}
BENCHMARK(BM_SkinMaskPerPixelMahalanobis)->Unit(benchmark::kMicrosecond);

static void BM_BareBlur5x5(benchmark::State& state) {
  const cv::Mat lab = sensing::ToLab(Frame().bgr);
  cv::Mat smooth;
  for (auto _ : state) {
    cv::blur(lab, smooth, cv::Size(5, 5));
    benchmark::DoNotOptimize(smooth.data);
  }
}
BENCHMARK(BM_BareBlur5x5)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
