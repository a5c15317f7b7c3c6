#include "perception/perception.hpp"

#include "robot/kinematics.hpp"

namespace simrip {

Perception::Perception(const WorldModel& model, const ArmModel& arm, const render::Intrinsics& intrinsics,
                       const PerceptionConfig& config)
    : arm_(arm), config_(config), vision_(intrinsics, config.vision), objecter_(model, config.objecter) {}

bool Perception::HeadMoved(const Eigen::Isometry3d& X_WC) const {
  if (!last_X_WC_) return false;
  const Eigen::Isometry3d change = last_X_WC_->inverse() * X_WC;
  return change.translation().norm() > config_.still_translation ||
         Eigen::AngleAxisd(change.linear()).angle() > config_.still_rotation;
}

std::optional<render::Camera> Perception::camera() const {
  if (!last_X_WC_) return std::nullopt;
  return render::Camera{vision_.intrinsics(), *last_X_WC_};
}

void Perception::OnFrame(const cv::Mat& bgr, const JointVector& sensed, const WorldState& belief, Tick tick,
                         TickInput& input) {
  const Eigen::Isometry3d X_WC = ForwardKinematics(arm_, sensed).X_WC;
  const bool moving = HeadMoved(X_WC);
  FramePercepts percepts = vision_.See(bgr, X_WC);
  percepts.head_moving = moving;
  last_X_WC_ = X_WC;
  hand_seen_.reset();
  if (percepts.hand) hand_seen_ = HandSighting{*percepts.hand, percepts.camera};
  ++counts_.frames;
  if (moving) ++counts_.frames_head_moving;
  if (moving && config_.head_motion == HeadMotion::kIgnore) {
    ++counts_.frames_ignored;
    return;
  }
  if (percepts.user_head_W) {
    input.user_head = Vec3{percepts.user_head_W->x(), percepts.user_head_W->y(), percepts.user_head_W->z()};
  }
  auto observations = objecter_.Update(percepts, belief, tick);
  input.observations.insert(input.observations.end(), observations.begin(), observations.end());
}

}  // namespace simrip
