// SimRip — the software renderer: a drawing seen through a pinhole camera, with exact per-pixel
// occlusion, Lambert shading plus ambient, specular highlights and cast shadows when the light
// has them, and which primitive every pixel shows.
#pragma once

#include <cstdint>
#include <expected>
#include <string>

#include <opencv2/core/mat.hpp>

#include "render/camera.hpp"
#include "render/drawing.hpp"
#include "render/shadow_map.hpp"

namespace simrip::render {

inline constexpr std::int32_t kNoPrimitive = -1;  //!< id of a pixel showing the background
inline constexpr std::int32_t kFloorId = -2;      //!< id of a pixel showing the floor

//! One frame, each image the intrinsics' size with row 0 at the top.
struct Rendering {
  cv::Mat image;  //!< CV_8UC3 in OpenCV's BGR order
  cv::Mat ids;    //!< CV_32SC1: index into Drawing::primitives, or kFloorId, or kNoPrimitive
  cv::Mat depth;  //!< CV_64FC1: z_C in metres of what each pixel shows, +infinity where nothing
  //! What the last frame's shadows were worked out in, kept so the next frame's reuse it.
  struct ShadowBuffers {
    ShadowMap map;
    cv::Mat reach;   //!< MarkShadowReach's mask
    cv::Mat ids;     //!< CV_32SC1: each pixel's primitive, when `ids` above is not drawn
    cv::Mat facing;     //!< CV_64FC1: each pixel's surface normal dotted with the light's direction
    cv::Mat highlight;  //!< CV_64FC1: each pixel's specular highlight where fully lit
  } shadow_buffers;
};

//! Each pixel shows the nearest surface its centre's ray enters beyond kNearDepth. Inputs
//! CheckCamera or CheckDrawing refuse (0x0 or oversized images, NaNs, negative sizes, ...) give
//! their error message, and `out` is left as it was.
//!
//! Reuses out's buffers when they already have this size, as cv::VideoCapture::read does: a
//! camera rendering every frame allocates nothing after the first (fresh buffers cost page
//! faults comparable to the drawing itself), but shallow copies of an earlier frame's images
//! see them overwritten; clone() what must outlive the next frame.
std::expected<void, std::string> RenderInto(const Drawing& drawing, const Camera& camera, Rendering& out);

//! RenderInto without the id image: out.ids is released and never written, the image and
//! depth are RenderInto's to the bit. For cameras, which deliver only the colours. With
//! `threads` > 1 that many threads (this one and threads - 1 started for the frame) draw
//! interleaved rows; the result is the same bits for any number.
std::expected<void, std::string> RenderImageInto(const Drawing& drawing, const Camera& camera, Rendering& out,
                                                 int threads = 1);

//! RenderInto fresh buffers.
std::expected<Rendering, std::string> RenderWithIds(const Drawing& drawing, const Camera& camera);

//! RenderWithIds' image alone.
std::expected<cv::Mat, std::string> Render(const Drawing& drawing, const Camera& camera);

}  // namespace simrip::render
