// SimRip tests — a real robot's input made from the simulated tabletop: the head camera's
// frames with the joint angles, forces and gripper sensed when each was taken, captured by the
// plant feed tabletop/tabletop_source.cpp runs (a frame before the plant steps into its tick),
// so ingesting them must reproduce the TabletopSource path. Only tests read the plant's truth.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tabletop/plant_feed.hpp"
#include "tabletop/tabletop_source.hpp"

namespace simrip::testing {

struct PlantFrame {
  double t = 0.0;  //!< seconds: the instant the frame was taken
  Tick tick = 0;   //!< the step it drives in the TabletopSource path
  cv::Mat bgr;
  std::array<double, kArmJoints> joints{};
  std::array<double, kArmJoints> forces{};
  double gripper = 0.0;  //!< 0 open .. 1 closed
};

struct PlantFrames {
  std::vector<PlantFrame> frames;
  std::vector<PlantObjectSpec> specs;  //!< the true objects
  std::vector<ObjectTruth> truth;      //!< where they truly are after the last tick
  std::vector<bool> in_view;           //!< centre 20 px or more inside the last frame
};

//! Runs `scenario` for `ticks` 10 ms ticks and keeps every head-camera frame (10 Hz).
inline PlantFrames CapturePlantFrames(const std::string& scenario, std::uint64_t seed, Tick ticks) {
  const WorldModel model;
  auto tabletop = MakeTabletopScenario(scenario, seed);
  const ArmModel& arm = tabletop->plant().config().arm;
  HeadCamera camera({}, arm, seed);
  PlantFrames out;
  {
    // The very plant side a TabletopSource runs, kept in step.
    PlantFeed feed(*tabletop, camera, nullptr, model.dt / kControlPeriod, false);
    for (Tick tick = 1; tick <= ticks; ++tick) {
      PlantTick plant = feed.Next();
      if (!plant.frame) continue;
      PlantFrame captured;
      captured.t = plant.frame->t;
      captured.tick = tick;
      captured.bgr = std::move(plant.frame->image);
      const Proprioception& sensed = plant.at_frame;
      for (int i = 0; i < kArmJoints; ++i) {
        captured.joints[i] = sensed.joint_angles[i];
        captured.forces[i] = sensed.joint_torques[i];
      }
      captured.gripper = 1.0 - sensed.gripper_opening / arm.gripper.max_opening;
      out.frames.push_back(std::move(captured));
    }
  }
  const PlantTruth truth(tabletop->plant());
  const render::Camera lens{camera.intrinsics(), truth.camera_pose()};
  for (int i = 0; i < truth.object_count(); ++i) {
    out.specs.push_back(truth.object_spec(i));
    out.truth.push_back(truth.object(i));
    const auto uv = render::Project(lens, out.truth.back().position);
    constexpr double kMargin = 20.0;
    out.in_view.push_back(uv && uv->x() >= kMargin && uv->y() >= kMargin &&
                          uv->x() <= lens.intrinsics.width - 1 - kMargin &&
                          uv->y() <= lens.intrinsics.height - 1 - kMargin);
  }
  return out;
}

//! The frame encoded as `extension` (".png", ".jpg": quality 95).
inline std::vector<unsigned char> Encode(const cv::Mat& bgr, const std::string& extension) {
  std::vector<unsigned char> bytes;
  const std::vector<int> params = extension == ".png" ? std::vector<int>{} : std::vector<int>{cv::IMWRITE_JPEG_QUALITY, 95};
  if (!cv::imencode(extension, bgr, bytes, params)) throw std::runtime_error("imencode failed for " + extension);
  return bytes;
}

}  // namespace simrip::testing
