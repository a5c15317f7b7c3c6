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
  //! The area the tokens' centres lie in, W metres: the arm's reach for a top grasp today.
  double x_min = -0.26, x_max = -0.02, y_max = 0.21;
  double gap = 0.05;  //!< between two tokens' footprints, at least: room for the fingers
};

//! A scene named "soak-<seed>" with no script: the robot watches the middle of the area.
Scene RandomTabletop(std::uint64_t seed, const TabletopSpread& spread = {});

}  // namespace simrip
