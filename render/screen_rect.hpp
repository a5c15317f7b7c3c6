// SimRip — which pixels a convex solid can cover: the image rectangle of its bounding box's
// projection, clipped at the near plane, so the render loop ray-casts only those pixels.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "render/camera.hpp"

namespace simrip::render {

//! Inclusive pixel ranges, inside the image.
struct PixelRect {
  int col0, col1;
  int row0, row1;
};

//! Corners of a bounding box in C, corner i at the -/+ end of the box's first, second and third
//! axis as bits 0, 1 and 2 of i are clear/set (so edges join corners one bit apart).
using BoxCorners = std::array<Eigen::Vector3d, 8>;

//! Every pixel whose centre's ray meets the box at depth >= kNearDepth lies in the rectangle;
//! none if the box is wholly behind the near plane or off the image.
std::optional<PixelRect> ScreenRect(const BoxCorners& corners_C, const Intrinsics& intrinsics);

}  // namespace simrip::render
