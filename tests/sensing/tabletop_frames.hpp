// SimRip — test helpers: the background colours learned from a plant scene's own first
// head-camera frame, objects and all, as the robot must learn them: its scenarios start with the
// objects already on the table, and no view of the bare table is ever had.
#pragma once

#include <cstdint>

#include "plant/head_camera.hpp"
#include "plant/plant.hpp"
#include "sensing/background_colours.hpp"

namespace simrip::testing {

//! Learns one frame of `plant` as it is now, through a camera of its own (`seed`), so the
//! test's camera and its noise are left untouched.
inline sensing::BackgroundColours FirstFrameBackground(const Plant& plant, std::uint64_t seed = 99) {
  HeadCamera camera({}, plant.config().arm, seed);
  sensing::BackgroundColours background;
  background.Learn(sensing::ToLab(camera.Capture(plant, 0).image));
  return background;
}

}  // namespace simrip::testing
