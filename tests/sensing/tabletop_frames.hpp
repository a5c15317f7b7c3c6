// SimRip — test helpers: head-camera frames of plant scenes, and a background model learned
// from the empty table seen from a scenario's starting pose (as a real robot would learn it
// before objects are put down).
#pragma once

#include "plant/head_camera.hpp"
#include "plant/plant.hpp"
#include "sensing/background_model.hpp"

namespace simrip::testing {

//! Learns `frames` noisy frames of the bare table with the arm held at `angles`.
inline sensing::BackgroundModel EmptyTableBackground(const JointVector& angles, int frames = 20) {
  PlantConfig config;
  config.initial_angles = angles;
  const Plant empty(config);
  HeadCamera camera({}, config.arm, 99);
  sensing::BackgroundModel background;
  for (int i = 0; i < frames; ++i) background.Learn(sensing::ToLab(camera.Capture(empty, 0).image));
  return background;
}

}  // namespace simrip::testing
