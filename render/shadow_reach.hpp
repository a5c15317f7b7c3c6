// SimRip — where in the image a caster's shadow can fall: the image of its shadow volume from
// the highest receiver's height down to the table top (or to the floor, for a caster below the
// table top), the convex hull of its bounding box's corners swept along the light, clipped at
// the near plane. Only pixels in some caster's reach are tested against the shadow map.
#pragma once

#include <opencv2/core/mat.hpp>

#include "render/camera.hpp"
#include "render/drawing.hpp"

namespace simrip::render {

//! 255 where a casting primitive's shadow or penumbra can fall, 0 elsewhere (CV_8UC1, the
//! camera's size), for a light of angular radius `softness`. The whole image when the light
//! stands less than 3° above the horizon, where shadows run far.
void MarkShadowReach(const Drawing& drawing, const Camera& camera, const Eigen::Vector3d& toward_light_W,
                     double softness, cv::Mat& reach);

}  // namespace simrip::render
