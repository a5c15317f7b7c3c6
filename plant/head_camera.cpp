#include "plant/head_camera.hpp"

#include <stdexcept>

#include "plant/true_scene.hpp"
#include "robot/body_io.hpp"

namespace simrip {

HeadCamera::HeadCamera(const HeadCameraConfig& config, const ArmModel& arm, std::uint64_t seed)
    : config_(config),
      intrinsics_(render::IntrinsicsFromHorizontalFov(config.width, config.height, arm.camera.horizontal_fov)),
      ticks_per_frame_(config.frame_period / kControlPeriod),
      noise_(seed) {
  if (ticks_per_frame_ <= 0) throw std::invalid_argument("the camera's frame period must be at least 5 ms");
  if (config.width <= 0 || config.height <= 0) throw std::invalid_argument("the camera's image size must be positive");
}

bool HeadCamera::Due(std::int64_t tick) const { return tick % ticks_per_frame_ == 0; }

CameraFrame HeadCamera::Capture(const Plant& plant, std::int64_t tick) {
  const render::Camera camera{intrinsics_, PlantTruth(plant).camera_pose()};
  if (auto failed = render::RenderInto(TrueScene(plant), camera, rendering_); !failed) {
    throw std::runtime_error("the head camera could not render: " + failed.error());
  }
  CameraFrame frame;
  frame.tick = tick;
  frame.t = static_cast<double>(tick) * kControlPeriodSeconds;
  frame.image = rendering_.image.clone();
  cv::Mat noise(frame.image.size(), CV_16SC3);
  noise_.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(config_.noise_sigma));
  cv::Mat noisy;
  frame.image.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(frame.image, CV_8UC3);  // saturates at 0 and 255, as a sensor does
  return frame;
}

}  // namespace simrip
