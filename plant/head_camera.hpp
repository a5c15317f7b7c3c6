// SimRip — Ripley's head camera on the ground-truth tabletop: renders the true scene from the
// camera's true pose, with sensor noise, at its own frame rate. The only way the mental
// model's side will learn where objects are.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "plant/plant.hpp"
#include "render/camera.hpp"
#include "render/render.hpp"

namespace simrip {

struct HeadCameraConfig {
  int width = 640;
  int height = 480;
  std::chrono::milliseconds frame_period{100};  //!< 10 Hz, the paper's vision rate
  //! Gaussian pixel noise, 8-bit levels, one standard deviation: each channel of each pixel
  //! gets an independent sample rounded to a whole level, and saturates at 0 and 255.
  double noise_sigma = 3.0;
  //! Threads that draw and add noise to each frame (this one and threads - 1 started per
  //! frame); a frame is the same bits for any number.
  int threads = 1;
};

//! One image as the camera delivers it: the control tick it was taken at and the pixels.
struct CameraFrame {
  std::int64_t tick = 0;  //!< control periods since the body started (Proprioception::tick)
  double t = 0.0;         //!< seconds
  cv::Mat image;          //!< CV_8UC3, BGR
};

class HeadCamera {
 public:
  //! Fails (std::invalid_argument) on sizes the renderer refuses or a non-positive period.
  HeadCamera(const HeadCameraConfig& config, const ArmModel& arm, std::uint64_t seed);

  //! True on the control ticks a frame is taken (tick 0, then every frame period).
  bool Due(std::int64_t tick) const;
  //! Renders what the camera sees now; its noise comes from the camera's own seeded generator.
  CameraFrame Capture(const Plant& plant, std::int64_t tick);

  const render::Intrinsics& intrinsics() const { return intrinsics_; }

 private:
  HeadCameraConfig config_;
  render::Intrinsics intrinsics_;
  //! Adds the noise to rows offset, offset + step, ... of `clean` into `noisy`, row r's
  //! samples from the generator started at key + r * kRowStride.
  void AddNoise(const cv::Mat& clean, cv::Mat& noisy, std::uint64_t key, int offset, int step) const;
  //! Scales the rendered frame's channels as the exposure and white balance stand at `t`.
  void Drift(const CameraDrift& drift, double t);

  std::int64_t ticks_per_frame_;
  //! kNoiseTable rounded Gaussian samples drawn once from the seed (plus a copy of the first
  //! kNoiseRun after them, so a run never wraps). Each row of a frame reads runs of kNoiseRun
  //! of them from offsets a seeded generator picks: as Gaussian as drawing every sample, at the
  //! cost of a copy, where cv::RNG's Box–Muller per sample cost more than the rendering.
  std::vector<std::int16_t> noise_table_;
  std::uint64_t noise_state_;  //!< splitmix64: one key per frame, from which each row's stream starts
  std::array<double, 4> drift_phases_;  //!< radians: the exposure's, then blue's, green's and red's
  render::Rendering rendering_;
};

}  // namespace simrip
