// SimRip — a colour word for what the vision saw: the basic hue nearest to a region's mean
// colour. Shading changes a surface's lightness, not its hue, so chromatic colours are named by
// their hue angle in Lab's a–b plane, and only colours too grey for a hue by lightness.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "world/types.hpp"

namespace simrip {

//! The name and the sRGB value of a mean colour given in OpenCV's 8-bit Lab.
Color NameColour(const Eigen::Vector3d& lab);

//! An sRGB colour in OpenCV's 8-bit Lab, the space regions are described in.
Eigen::Vector3d LabOfRgb(const std::array<std::uint8_t, 3>& rgb);

//! The chroma (a − 128, b − 128) a surface of colour `lab` (8-bit Lab) shows when shading makes
//! it `lightness` (8-bit L): dimming scales X, Y and Z alike, so a* and b* scale as L* + 16
//! does, and a face turned from the light is the same colour with less chroma. Exact where
//! Lab's cube root holds; on the darkest faces, whose blue or red is near black, within 10 units.
Eigen::Vector2d ChromaAtLightness(const Eigen::Vector3d& lab, double lightness);

}  // namespace simrip
