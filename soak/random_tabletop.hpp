// SimRip — random tabletops for the soak: tokens (balls and blocks, 3 to 6 cm, the five token
// colours, 0.02 to 0.5 kg) scattered apart over the area the arm reaches and grasps from
// above, the same for the same seed.
#pragma once

#include <cstdint>

#include "plant/scenarios/scene.hpp"

namespace simrip {

struct TabletopSpread {
  int min_tokens = 6;
  int max_tokens = 9;
  //! The area the tokens' centres lie in, W metres, and where free puts go: by default the
  //! middle of the robot's half, where the soaks before the shared workspace ran.
  double x_min = -0.26, x_max = -0.02, y_max = 0.21;
  double gap = 0.05;  //!< between two tokens' footprints, at least: room for the fingers
  //! s of episode time within which the user's push off the table falls (odd seeds only).
  double push_from = 15.0, push_until = 45.0;
  //! Times the user holds a hand over a token amid the robot's commands (every seed), each
  //! for hover_seconds at a seeded time within the push window: the robot must wait for it
  //! wherever its way runs through.
  int hovers = 2;
  double hover_seconds = 3.0;
};

//! Tokens over the whole workspace the arm is built for (robot/arm_model.hpp), their centres
//! 2 cm inside its edges.
TabletopSpread WorkspaceSpread();

//! A scene named "soak-<seed>": the robot watches the middle of the area. On an odd seed the
//! user, amid the robot's commands at a seeded time, pushes the token nearest a side edge off
//! the table there (where it lies then; left alone if the robot holds it up). On every seed
//! the user also holds a hand over a token's place, its fingers 3 cm above the tallest token's
//! height, `hovers` times.
Scene RandomTabletop(std::uint64_t seed, const TabletopSpread& spread = {});

}  // namespace simrip
