// SimRip bench — a renderer's drawing as a POV-Ray scene, for test frames that do not come from
// the project's own renderer: the same primitives, table and camera, but POV-Ray's point light,
// gamma-correct shading, anti-aliased edges and specular highlights.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "render/camera.hpp"
#include "render/drawing.hpp"

namespace simrip::bench {

struct PovLight {
  Eigen::Vector3d position_W{0.25, 0.35, 1.6};  //!< a point light, metres
  std::array<double, 3> colour{1.0, 1.0, 1.0};  //!< linear RGB; also the ambient light's tint
  double ambient = 0.35;   //!< share of a surface's colour lit by the room whatever the light
  double specular = 0.3;   //!< highlight strength on everything but the table (the drawing's non-casters)
  double roughness = 0.005;  //!< highlight size: POV-Ray's `roughness`, glossy plastic
  //! 0 for hard shadows; else the side of a square area light, metres, for soft ones.
  double area_size = 0.0;
};

//! The POV-Ray 3.7 scene (left-handed: POV's y is W's z) that shows `drawing` from `camera`
//! under `light`. Pixel centres are matched to the camera's intrinsics, so a point lands
//! where render::Project puts it; colours are sRGB, shaded in linear light.
std::string PovScene(const render::Drawing& drawing, const render::Camera& camera, const PovLight& light);

}  // namespace simrip::bench
