// SimRip — the colours of everything on the tabletop but its objects, shared by the plant's
// true drawing and the mental model's synthetic views: a mental view and a camera frame of the
// same moment then look alike, and what differs is belief.
#pragma once

#include "render/drawing.hpp"

namespace simrip::render {

inline constexpr Rgb kTableColour{170, 140, 105};
inline constexpr Rgb kFloorColour{90, 85, 80};
inline constexpr Rgb kArmColour{150, 150, 158};
inline constexpr Rgb kHeadColour{110, 110, 120};
inline constexpr Rgb kBackgroundColour{60, 64, 72};
inline constexpr Rgb kSkinColour{224, 172, 138};

}  // namespace simrip::render
