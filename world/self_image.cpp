#include "world/self_image.hpp"

namespace simrip {

const SelfImageGeometry& RipleyGeometry() {
  static const SelfImageGeometry geometry = [] {
    const ArmModel arm = ArmModel::Ripley();
    SelfImageGeometry g;
    g.base = {arm.base.x(), arm.base.y(), arm.base.z()};
    for (int i = 0; i < kArmJoints; ++i) g.link_lengths[i] = arm.links[i].length;
    g.link_radius = arm.links.front().radius;
    g.head_size = {arm.head_size.x(), arm.head_size.y(), arm.head_size.z()};
    return g;
  }();
  return geometry;
}

ArmModel SelfImageArm(const WorldModel& model) {
  ArmModel arm = ArmModel::Ripley();
  arm.base = Eigen::Vector3d(model.robot_base[0], model.robot_base[1], model.robot_base[2]);
  for (int i = 0; i < kArmJoints; ++i) {
    arm.links[i].length = model.link_lengths[i];
    arm.links[i].radius = model.link_radius;
  }
  arm.head_size = Eigen::Vector3d(model.head_size[0], model.head_size[1], model.head_size[2]);
  return arm;
}

JointVector SensedAngles(const RobotReading& reading) {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = static_cast<double>(reading.joints[i]);
  return q;
}

}  // namespace simrip
