// SimRip — what may hide the model's objects in one frame: each solid the model has, drawn into
// the image as a capsule (a disc swept along a segment) that holds its silhouette. The other
// objects, the robot's self-image (links, head and fingers, posed by the held proprioception),
// the user's head and the hand seen in the frame all count: in front of an object they hide it,
// and behind it, touching it in the image, they merge with it into one foreground region that
// matches neither. So an object one of them overlaps was not in plain view, and not finding it
// says nothing of whether it is there.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "render/camera.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! A solid's reach in the image: pixels within `radius` of the segment from `a` to `b`.
struct ImageCapsule {
  Eigen::Vector2d a, b;
  double radius = 0.0;
};

class FrameCover {
 public:
  //! The cover in the frame taken by `camera` of the world `belief` describes; `hand_box` is
  //! the user's hand in that frame, if seen. Two silhouettes closer than `margin_px` touch.
  FrameCover(const render::Camera& camera, const WorldModel& model, const WorldState& belief,
             const std::optional<cv::Rect>& hand_box, double margin_px);

  //! Whether anything but the object itself overlaps its silhouette in the image. False for an
  //! object behind the camera or one the model does not have.
  bool Covered(ObjectId id) const;
  //! The objects whose silhouettes hold the image point of p_W, in the model's order.
  std::vector<ObjectId> ObjectsAt(const Eigen::Vector3d& p_W) const;

 private:
  struct ObjectCapsule {
    ObjectId id;
    ImageCapsule capsule;
  };

  void AddSelfImage(const WorldModel& model, const RobotReading& reading);
  //! Adds the segment p0_W–p1_W of the given radius, cut where it passes behind the camera.
  void AddSegment(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p1_W, double radius);

  render::Camera camera_;
  double margin_px_;
  std::vector<ObjectCapsule> objects_;
  std::vector<ImageCapsule> others_;  //!< the self-image and the user's head
  std::optional<cv::Rect> hand_box_;
};

}  // namespace simrip
