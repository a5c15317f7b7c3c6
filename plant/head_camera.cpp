#include "plant/head_camera.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "plant/true_scene.hpp"
#include "robot/body_io.hpp"

namespace simrip {
namespace {

constexpr int kNoiseTableBits = 17;
constexpr std::size_t kNoiseTable = std::size_t{1} << kNoiseTableBits;  // 256 KiB of int16: stays in L2
constexpr int kNoiseRun = 16;                                            // samples per offset drawn

std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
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
  if (config.noise_sigma > 0.0) {
    cv::RNG rng(seed);
    noise_table_.resize(kNoiseTable + kNoiseRun);
    for (std::size_t i = 0; i < kNoiseTable; ++i) {
      // Beyond ±255 a sample saturates every pixel anyway.
      noise_table_[i] = static_cast<std::int16_t>(std::clamp(cvRound(rng.gaussian(config.noise_sigma)), -255, 255));
    }
    std::copy_n(noise_table_.begin(), kNoiseRun, noise_table_.begin() + kNoiseTable);
    noise_row_.resize(static_cast<std::size_t>(config.width) * 3 + kNoiseRun);
  }
}

void HeadCamera::AddNoise(const std::uint8_t* clean, std::uint8_t* noisy, int channels) {
  // Runs of the table at seeded offsets, three 21-bit offsets per draw.
  std::int16_t* row = noise_row_.data();
  for (int i = 0; i < channels;) {
    std::uint64_t bits = SplitMix64(noise_state_);
    for (int k = 0; k < 3 && i < channels; ++k, i += kNoiseRun, bits >>= 21) {
      std::memcpy(row + i, noise_table_.data() + (bits & (kNoiseTable - 1)), kNoiseRun * sizeof(std::int16_t));
    }
  }
  for (int i = 0; i < channels; ++i) {  // vectorised: widen, add, clamp, narrow
    noisy[i] = static_cast<std::uint8_t>(std::clamp(clean[i] + row[i], 0, 255));
  }
}

bool HeadCamera::Due(std::int64_t tick) const { return tick % ticks_per_frame_ == 0; }

CameraFrame HeadCamera::Capture(const Plant& plant, std::int64_t tick) {
  const render::Camera camera{intrinsics_, PlantTruth(plant).camera_pose()};
  if (auto failed = render::RenderImageInto(TrueScene(plant), camera, rendering_); !failed) {
    throw std::runtime_error("the head camera could not render: " + failed.error());
  }
  CameraFrame frame;
  frame.tick = tick;
  frame.t = static_cast<double>(tick) * kControlPeriodSeconds;
  if (noise_table_.empty()) {
    frame.image = rendering_.image.clone();
    return frame;
  }
  frame.image.create(rendering_.image.size(), CV_8UC3);
  const int channels = rendering_.image.cols * 3;
  for (int r = 0; r < rendering_.image.rows; ++r) {
    AddNoise(rendering_.image.ptr<std::uint8_t>(r), frame.image.ptr<std::uint8_t>(r), channels);
  }
  return frame;
}

}  // namespace simrip
