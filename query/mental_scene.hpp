// SimRip — synthetic vision: the mental model as the renderer's scene, the cameras of its
// viewers (the robot's head camera, the user's eyes, above the table, a free camera), and one
// view encoded as PNG. What GET /v1/render shows: "the table through the user's eyes".
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "query/query_service.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! Image sizes a view may ask for: a thumbnail at least, a 1280x960 frame at most, so one
//! request costs at most a few tens of milliseconds of drawing.
inline constexpr int kMinViewWidth = 16;
inline constexpr int kMaxViewWidth = 1280;
inline constexpr int kMinViewHeight = 16;
inline constexpr int kMaxViewHeight = 960;
//! Field of view across the image width of the user's eyes, the top view and a free camera
//! (about 57 degrees, near the head camera's); the robot view uses its camera's own.
inline constexpr double kViewHorizontalFov = 1.0;

enum class Viewer : std::uint8_t {
  kRobot,  //!< the head camera, posed by the held joint reading
  kUser,   //!< eyes at the tracked user head, looking at the table centre
  kTop,    //!< above the table looking down, the user's side at the top of the image
  kFree,   //!< eye_W looking at look_W
};

//! One view of the mental model.
struct ViewSpec {
  Viewer viewer = Viewer::kTop;
  int width = 320;   //!< pixels
  int height = 240;  //!< pixels
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero();   //!< kFree only
  Eigen::Vector3d look_W = Eigen::Vector3d::Zero();  //!< kFree only
};

//! "robot", "user", "top"; the free camera has no name (it is given by eye and look).
std::optional<Viewer> ParseViewer(std::string_view name);

//! The table, the floor, every object not gone where and as the model believes it (out of
//! view and occluded ones too: object permanence), the self-image at the held joint reading
//! (the zero pose before any, as the world poses it), and the user's head when tracked and
//! `with_user_head` (false for a view from the user's own eyes).
render::Scene MentalScene(const WorldState& state, const WorldModel& model, bool with_user_head = true);

//! The camera of `view` at `state`. kBadRequest for a size outside the bounds above, a free
//! eye or look that is not finite, or an eye on its look; kNotYetSeen for the user view with
//! no user tracked.
QueryResult<render::Camera> ViewCamera(const WorldState& state, const WorldModel& model, const ViewSpec& view);

//! The view rendered and encoded as PNG (the whole request's work but the lookup of `state`);
//! errors as ViewCamera's.
QueryResult<std::vector<unsigned char>> RenderViewPng(const WorldState& state, const WorldModel& model,
                                                      const ViewSpec& view);

}  // namespace simrip
