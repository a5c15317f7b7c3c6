// SimRip — the reference Ripley and small helpers on the arm's description.
#include "robot/arm_model.hpp"

#include <algorithm>

namespace simrip {

ArmModel ArmModel::Ripley() {
  ArmModel m;
  // Shoulder to elbow 0.50 m, elbow to wrist 0.42 m: from its post (ArmModel::base) the hand
  // comes down from above as far as x = +0.20 at |y| = 0.45, 1.19 m straight in all.
  const std::array<double, kArmJoints> lengths{0.06, 0.26, 0.24, 0.08, 0.34, 0.04, 0.03};
  // Heavier near the base, as actuators and structure are; the distal links carry little.
  const std::array<double, kArmJoints> masses{0.8, 0.9, 0.7, 0.3, 0.5, 0.2, 0.15};
  // Torque limits cover the arm's own weight stretched out (about 21 N·m at the shoulder with
  // a 0.5 kg load) with margin for acceleration.
  const std::array<double, kArmJoints> torques{20.0, 40.0, 8.0, 20.0, 5.0, 6.0, 3.0};
  for (int i = 0; i < kArmJoints; ++i) {
    const bool pitch = i % 2 == 1;
    m.joints[i].axis = pitch ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    // Pitches stop short of folding a link back onto its neighbour; the elbow folds further,
    // so the hand comes down near the post as well as far out.
    const double limit = i == 3 ? 2.9 : pitch ? 2.4 : 2.9;
    m.joints[i].min_angle = -limit;
    m.joints[i].max_angle = limit;
    m.joints[i].max_torque = torques[i];
    m.links[i] = {lengths[i], 0.03, masses[i]};
  }
  // The camera looks out of the head's front (+x) face.
  Eigen::Matrix3d R_HC;
  R_HC.col(0) = -Eigen::Vector3d::UnitY();
  R_HC.col(1) = -Eigen::Vector3d::UnitZ();
  R_HC.col(2) = Eigen::Vector3d::UnitX();
  m.camera.X_HC.linear() = R_HC;
  m.camera.X_HC.translation() = Eigen::Vector3d(m.head_size.x() / 2.0, 0.0, 0.0);
  return m;
}

double ArmModel::StraightLength() const {
  double length = 0.0;
  for (const LinkSpec& link : links) length += link.length;
  return length + head_size.z() + gripper.finger_size.z();
}

JointVector ArmModel::Clamp(const JointVector& q) const {
  JointVector clamped;
  for (int i = 0; i < kArmJoints; ++i) clamped[i] = std::clamp(q[i], joints[i].min_angle, joints[i].max_angle);
  return clamped;
}

bool ArmModel::WithinLimits(const JointVector& q) const {
  for (int i = 0; i < kArmJoints; ++i) {
    if (q[i] < joints[i].min_angle || q[i] > joints[i].max_angle) return false;
  }
  return true;
}

}  // namespace simrip
