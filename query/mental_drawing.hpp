// SimRip — synthetic vision: the mental model as the renderer's drawing, the cameras of its
// viewers (the robot's head camera, the user's eyes, above the table, a free eye, an object),
// and one view encoded as PNG. What GET /v1/render shows: "the table through the user's eyes".
#pragma once

#include <vector>

#include "query/query_service.hpp"
#include "query/viewer.hpp"
#include "render/camera.hpp"
#include "render/drawing.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! Image sizes a view may ask for: a thumbnail at least, a 1280x960 frame at most, so one
//! request costs at most a few tens of milliseconds of drawing.
inline constexpr int kMinViewWidth = 16;
inline constexpr int kMaxViewWidth = 1280;
inline constexpr int kMinViewHeight = 16;
inline constexpr int kMaxViewHeight = 960;
//! Field of view across the image width of every viewer but the robot (about 57 degrees, near
//! the head camera's), whose view uses its camera's own.
inline constexpr double kViewHorizontalFov = 1.0;

//! One view of the mental model: a viewer as relations name them (query/viewer.hpp) and a size.
struct ViewSpec {
  ViewerSpec viewer;  //!< kTop unless told
  int width = 320;    //!< pixels
  int height = 240;   //!< pixels
};

//! The table, the floor, every object not gone where and as the model believes it (out of
//! view and occluded ones too: object permanence), the self-image at the held joint reading
//! (the zero pose before any, as the world poses it), and the user's head when tracked and
//! `with_user_head` (false for a view from the user's own eyes).
render::Drawing MentalDrawing(const WorldState& state, const WorldModel& model, bool with_user_head = true);

//! The camera of `view` at `state`: the robot's head camera; the user's eyes looking at the
//! table centre; above the table centre looking down (the whole table in view, the user's side
//! up); eye_W looking at look_W; an object's believed centre looking at look_W. kBadRequest for
//! a size outside the bounds above, an eye or look that is not finite, or an eye on its look;
//! kNotYetSeen for the user view with no user tracked; kUnknownObject for an object viewer not
//! in the model or gone.
QueryResult<render::Camera> ViewCamera(const WorldState& state, const WorldModel& model, const ViewSpec& view);

//! The view rendered and encoded as PNG (the whole request's work but the lookup of `state`);
//! errors as ViewCamera's.
QueryResult<std::vector<unsigned char>> RenderViewPng(const WorldState& state, const WorldModel& model,
                                                      const ViewSpec& view);

}  // namespace simrip
