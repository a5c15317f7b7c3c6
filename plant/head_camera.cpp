#include "plant/head_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>


#include "plant/true_drawing.hpp"
#include "robot/body_io.hpp"

namespace simrip {
namespace {

constexpr int kNoiseTableBits = 17;
constexpr std::size_t kNoiseTable = std::size_t{1} << kNoiseTableBits;  // 256 KiB of int16: stays in L2
constexpr int kNoiseRun = 16;                                            // samples per offset drawn
constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;                  // splitmix64's increment
//! Row r's stream starts this many draws after row r - 1's: more than a row of 8192 pixels
//! needs, so the rows of a frame never share draws.
constexpr std::uint64_t kRowStride = 1024;

std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += kGamma);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

HeadCamera::HeadCamera(const HeadCameraConfig& config, const ArmModel& arm, std::uint64_t seed)
    : config_(config),
      intrinsics_(render::IntrinsicsFromHorizontalFov(config.width, config.height, arm.camera.horizontal_fov)),
      ticks_per_frame_(config.frame_period / kControlPeriod),
      noise_state_(seed ^ 0x5bd1e9955bd1e995ULL) {
  if (ticks_per_frame_ <= 0) throw std::invalid_argument("the camera's frame period must be at least 5 ms");
  if (config.width <= 0 || config.height <= 0) throw std::invalid_argument("the camera's image size must be positive");
  std::uint64_t phase_state = seed ^ 0x2545f4914f6cdd1dULL;
  for (double& phase : drift_phases_) phase = 2.0 * M_PI * static_cast<double>(SplitMix64(phase_state) >> 11) * 0x1.0p-53;
  if (config.noise_sigma > 0.0) {
    cv::RNG rng(seed);
    noise_table_.resize(kNoiseTable + kNoiseRun);
    for (std::size_t i = 0; i < kNoiseTable; ++i) {
      // Beyond ±255 a sample saturates every pixel anyway.
      noise_table_[i] = static_cast<std::int16_t>(std::clamp(cvRound(rng.gaussian(config.noise_sigma)), -255, 255));
    }
    std::copy_n(noise_table_.begin(), kNoiseRun, noise_table_.begin() + kNoiseTable);
  }
}

void HeadCamera::AddNoise(const cv::Mat& clean, cv::Mat& noisy, std::uint64_t key, int offset, int step) const {
  const int channels = clean.cols * 3;
  std::vector<std::int16_t> noise(static_cast<std::size_t>(channels) + kNoiseRun);
  for (int r = offset; r < clean.rows; r += step) {
    // Runs of the table at seeded offsets, three 21-bit offsets per draw.
    std::uint64_t state = key + static_cast<std::uint64_t>(r) * kRowStride * kGamma;
    for (int i = 0; i < channels;) {
      std::uint64_t bits = SplitMix64(state);
      for (int k = 0; k < 3 && i < channels; ++k, i += kNoiseRun, bits >>= 21) {
        std::memcpy(noise.data() + i, noise_table_.data() + (bits & (kNoiseTable - 1)), kNoiseRun * sizeof(std::int16_t));
      }
    }
    const std::uint8_t* in = clean.ptr<std::uint8_t>(r);
    std::uint8_t* out = noisy.ptr<std::uint8_t>(r);
    for (int i = 0; i < channels; ++i) {  // vectorised: widen, add, clamp, narrow
      out[i] = static_cast<std::uint8_t>(std::clamp(in[i] + noise[i], 0, 255));
    }
  }
}

void HeadCamera::Drift(const CameraDrift& drift, double t) {
  if (drift.exposure == 0.0 && drift.white_balance == 0.0) return;
  constexpr double kWhiteBalanceSlower = 1.6;
  const double exposure = 1.0 + drift.exposure * std::sin(2.0 * M_PI * t / drift.period + drift_phases_[0]);
  cv::Mat table(1, 256, CV_8UC3);
  for (int k = 0; k < 3; ++k) {
    const double gain = exposure * (1.0 + drift.white_balance * std::sin(2.0 * M_PI * t / (kWhiteBalanceSlower * drift.period) +
                                                                          drift_phases_[1 + k]));
    for (int level = 0; level < 256; ++level) table.at<cv::Vec3b>(0, level)[k] = cv::saturate_cast<std::uint8_t>(level * gain);
  }
  cv::LUT(rendering_.image, table, rendering_.image);
}

bool HeadCamera::Due(std::int64_t tick) const { return tick % ticks_per_frame_ == 0; }

CameraFrame HeadCamera::Capture(const Plant& plant, std::int64_t tick) {
  const render::Camera camera{intrinsics_, PlantTruth(plant).camera_pose()};
  const int threads = std::clamp(config_.threads, 1, config_.height);
  if (auto failed = render::RenderImageInto(TrueDrawing(plant), camera, rendering_, threads); !failed) {
    throw std::runtime_error("the head camera could not render: " + failed.error());
  }
  CameraFrame frame;
  frame.tick = tick;
  frame.t = static_cast<double>(tick) * kControlPeriodSeconds;
  Drift(plant.config().camera_drift, frame.t);
  if (noise_table_.empty()) {
    frame.image = rendering_.image.clone();
    return frame;
  }
  frame.image.create(rendering_.image.size(), CV_8UC3);
  const std::uint64_t key = SplitMix64(noise_state_);
  {
    std::vector<std::jthread> helpers;
    for (int band = 1; band < threads; ++band) {
      helpers.emplace_back([&, band] { AddNoise(rendering_.image, frame.image, key, band, threads); });
    }
    AddNoise(rendering_.image, frame.image, key, 0, threads);
  }
  return frame;
}

}  // namespace simrip
