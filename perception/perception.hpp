// SimRip — perception coupled to the mental model: each camera frame, with the joint angles
// sensed when it was taken, becomes the observations and the user's head for one step. The
// camera's pose comes from forward kinematics of the sensed angles, so the same code serves
// the simulated head camera and a real robot's ingested frames.
#pragma once

#include <cstdint>

#include "perception/objecter_3d.hpp"
#include "perception/vision.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! What to do with frames taken while the head moves. The paper ignored them; SimRip
//! compensates by default: every frame is projected from the pose the head had when it was
//! taken, and the 3-D Objecter matches in the table frame, which the head's motion leaves
//! alone. (The 2-D Objecter, working in the image, loses its tracks while the head turns and
//! so confirms no new object until the head settles.)
enum class HeadMotion : std::uint8_t { kCompensate, kIgnore };

struct PerceptionConfig {
  VisionConfig vision;
  Objecter3DConfig objecter;
  HeadMotion head_motion = HeadMotion::kCompensate;
  //! The head counts as moving when the camera moved more than this since the last frame:
  //! 2 mm or 0.3°, well above what the joint sensors' noise makes of a still head.
  double still_translation = 0.002;
  double still_rotation = 0.005;
};

struct PerceptionCounts {
  std::int64_t frames = 0;
  std::int64_t frames_head_moving = 0;  //!< frames taken while the head moved
  std::int64_t frames_ignored = 0;      //!< of those, set aside (HeadMotion::kIgnore)
};

class Perception {
 public:
  Perception(const WorldModel& model, const ArmModel& arm, const render::Intrinsics& intrinsics,
             const PerceptionConfig& config = {});

  //! Adds what the BGR frame says to `input`, the input of the step into `tick`; `belief` is
  //! the mental model at the instant the frame was taken (tick − 1), `sensed` the joint
  //! angles then. Throws std::invalid_argument on a frame of the wrong size or type.
  void OnFrame(const cv::Mat& bgr, const JointVector& sensed, const WorldState& belief, Tick tick, TickInput& input);

  const PerceptionCounts& counts() const { return counts_; }
  //! The user's hand in the latest frame, with the camera that saw it; nullopt when that
  //! frame showed none.
  const std::optional<HandSighting>& hand_seen() const { return hand_seen_; }
  //! The camera the latest frame was taken with (its pose from the sensed angles); none
  //! before the first frame.
  std::optional<render::Camera> camera() const;
  const Vision& vision() const { return vision_; }

 private:
  bool HeadMoved(const Eigen::Isometry3d& X_WC) const;

  ArmModel arm_;
  PerceptionConfig config_;
  Vision vision_;
  Objecter3D objecter_;
  std::optional<Eigen::Isometry3d> last_X_WC_;
  std::optional<HandSighting> hand_seen_;
  PerceptionCounts counts_;
};

}  // namespace simrip
