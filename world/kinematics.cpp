#include "world/kinematics.hpp"

namespace simrip {

ArmPose ForwardKinematics(const WorldModel& model, const std::array<float, kJointCount>& joints) {
  ArmPose pose;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = Eigen::Vector3d(model.robot_base[0], model.robot_base[1], model.robot_base[2]);
  for (int i = 0; i < kJointCount; ++i) {
    const Eigen::Vector3d axis = (i % 2 == 0) ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    frame.rotate(Eigen::AngleAxisd(static_cast<double>(joints[i]), axis));
    const double length = model.link_lengths[i];
    pose.links[i].center = frame * Eigen::Vector3d(0.0, 0.0, length / 2.0);
    pose.links[i].orientation = Eigen::Quaterniond(frame.rotation());
    frame.translate(Eigen::Vector3d(0.0, 0.0, length));
  }
  // The head sits on the last link with its gaze (+x) perpendicular to that link.
  pose.head.center = frame * Eigen::Vector3d(0.0, 0.0, model.head_size[2] / 2.0);
  pose.head.orientation = Eigen::Quaterniond(frame.rotation());
  return pose;
}

}  // namespace simrip
