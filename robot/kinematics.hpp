// SimRip — forward kinematics and Jacobians of Ripley's arm, in the table frame W.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "robot/arm_model.hpp"

namespace simrip {

//! Every frame of the arm for one configuration. Link frame L_i has its origin at joint i and
//! its +z along link i; the head frame H sits at the head box's centre, oriented as L_6.
struct ArmFrames {
  std::array<Eigen::Isometry3d, kArmJoints> X_WL;   //!< link frames, after joint i's rotation
  std::array<Eigen::Vector3d, kArmJoints> axis_W;   //!< joint i's axis in W
  std::array<Eigen::Vector3d, kArmJoints> link_centre_W;
  Eigen::Isometry3d X_WH;  //!< head box centre; +x the gaze, +z out along the arm
  Eigen::Isometry3d X_WC;  //!< camera: +z optical axis, +x image right, +y image down
  Eigen::Vector3d grasp_W;  //!< the point midway between the fingers

  Eigen::Vector3d approach() const { return X_WH.linear().col(2); }  //!< the gripper points along this
  Eigen::Vector3d closing_axis() const { return X_WH.linear().col(1); }  //!< the fingers close along this
  Eigen::Vector3d gaze() const { return X_WH.linear().col(0); }
};

ArmFrames ForwardKinematics(const ArmModel& model, const JointVector& q);

//! Rows 0..2: d(point)/dq of a point fixed to link `link` (joints past it do not move it);
//! rows 3..5: that link's angular velocity per joint rate. The head counts as link 6.
Eigen::Matrix<double, 6, kArmJoints> PointJacobian(const ArmFrames& frames, const Eigen::Vector3d& point_W,
                                                   int link = kArmJoints - 1);

}  // namespace simrip
