// SimRip — what the renderer accepts: image sizes, intrinsics, poses and shapes it can draw
// without overflow, each refusal saying which input and why.
#pragma once

#include <cstdint>
#include <expected>
#include <string>

#include "render/camera.hpp"
#include "render/drawing.hpp"

namespace simrip::render {

inline constexpr int kMaxImageSide = 8192;                //!< pixels, either side
inline constexpr std::int64_t kMaxImagePixels = 1 << 24;  //!< 16 Mpx: about 400 MB of buffers
//! Bound on every coordinate and size, metres; keeps squared terms far from overflow.
inline constexpr double kMaxExtent = 1e6;

//! Image size within limits; finite, positive focal lengths; a finite rigid pose.
std::expected<void, std::string> CheckCamera(const Camera& camera);

//! Finite, non-negative sizes and finite positions within kMaxExtent, rigid poses, a non-zero
//! light direction and ambient in [0, 1]; at most INT32_MAX primitives, so ids fit the id image.
std::expected<void, std::string> CheckDrawing(const Drawing& drawing);

}  // namespace simrip::render
