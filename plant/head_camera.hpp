// SimRip — Ripley's head camera on the ground-truth tabletop: renders the true scene from the
// camera's true pose, with sensor noise, at its own frame rate. The only way the mental
// model's side will learn where objects are.
#pragma once

#include <chrono>
#include <cstdint>

#include <opencv2/core.hpp>

#include "plant/plant.hpp"
#include "render/camera.hpp"
#include "render/render.hpp"

namespace simrip {

struct HeadCameraConfig {
  int width = 640;
  int height = 480;
  std::chrono::milliseconds frame_period{100};  //!< 10 Hz, the paper's vision rate
  double noise_sigma = 3.0;  //!< Gaussian pixel noise, 8-bit levels, one standard deviation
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
  std::int64_t ticks_per_frame_;
  cv::RNG noise_;
  render::Rendering rendering_;
};

}  // namespace simrip
