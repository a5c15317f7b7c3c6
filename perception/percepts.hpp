// SimRip — what one camera frame told perception, in the table frame W: the objects seen and
// the user's head. The 3-D Objecter turns this into the mental model's observations.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "render/camera.hpp"
#include "world/types.hpp"

namespace simrip {

//! Whether an image box reaches the border of a frame of these intrinsics, so the border may
//! have cut what it bounds.
inline bool TouchesImageBorder(const cv::Rect& box, const render::Intrinsics& k) {
  return box.x <= 0 || box.y <= 0 || box.x + box.width >= k.width || box.y + box.height >= k.height;
}

//! One region of the frame, projected onto the table.
struct ObjectPercept {
  Eigen::Vector3d p_W;      //!< the object's centre on the table plane
  double size = 0.0;        //!< diameter of a ball, edge of a block, metres
  Shape shape = Shape::kBall;
  Color color;              //!< as seen: mean colour and its name
  Eigen::Vector3d lab;      //!< mean colour, 8-bit Lab, for matching
  //! The region touches the image border or the user's skin: the object is seen, but its
  //! centroid, size and shape are those of the part in sight, not of the object.
  bool partly_hidden = false;
  //! Shared by the regions cut by colour from one region (sensing::Region::cut_from): objects
  //! touching in the image, the nearer of which may hide part of the other; 0 if not cut.
  int cut_from = 0;
  int visual_id = 0;        //!< the 2-D Objecter's id for the region
  bool confirmed = false;   //!< the 2-D Objecter has seen it consistently enough
};

//! A hand pressing or pulling a token is about a token's height above the table, metres; the
//! hand's motion, not its place, is what perception uses, and that hardly depends on it.
inline constexpr double kHandHeight = 0.05;

//! The user's hand: the largest patch of skin that is not the head.
struct HandPercept {
  Eigen::Vector3d p_W;  //!< its centroid's ray cut with the plane of a hand on a token's top
  cv::Rect box;         //!< in the image
  double reach = 0.0;   //!< m from p_W, on that plane, to the farthest corner of `box` cast on it
};

//! Everything perception made of one frame.
struct FramePercepts {
  render::Camera camera;  //!< the intrinsics and X_WC the frame was taken with (sensed angles)
  std::vector<ObjectPercept> objects;
  std::optional<Eigen::Vector3d> user_head_W;
  std::optional<HandPercept> hand;
  //! The camera moved since the last frame (Perception's judgement from the sensed angles).
  bool head_moving = false;
  //! The background colours were learned afresh from this frame: the view is new, and what is
  //! foreground in it not yet sure.
  bool background_learned = false;
};

}  // namespace simrip
