// SimRip — forward kinematics: one rotation per joint, then the link's length along +z.
#include "robot/kinematics.hpp"

namespace simrip {

ArmFrames ForwardKinematics(const ArmModel& model, const JointVector& q) {
  ArmFrames f;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = model.base;
  for (int i = 0; i < kArmJoints; ++i) {
    const Eigen::Vector3d& axis = model.joints[i].axis;
    f.axis_W[i] = frame.linear() * axis;
    frame.rotate(Eigen::AngleAxisd(q[i], axis));
    f.X_WL[i] = frame;
    const double length = model.links[i].length;
    f.link_centre_W[i] = frame * Eigen::Vector3d(0.0, 0.0, length / 2.0);
    frame.translate(Eigen::Vector3d(0.0, 0.0, length));
  }
  f.X_WH = frame;
  f.X_WH.translate(Eigen::Vector3d(0.0, 0.0, model.head_size.z() / 2.0));
  f.X_WC = f.X_WH * model.camera.X_HC;
  f.grasp_W = f.X_WH * Eigen::Vector3d(0.0, 0.0, model.GraspOffset());
  return f;
}

Eigen::Matrix<double, 6, kArmJoints> PointJacobian(const ArmFrames& frames, const Eigen::Vector3d& point_W,
                                                   int link) {
  Eigen::Matrix<double, 6, kArmJoints> J = Eigen::Matrix<double, 6, kArmJoints>::Zero();
  for (int j = 0; j <= link; ++j) {
    const Eigen::Vector3d& axis = frames.axis_W[j];
    J.block<3, 1>(0, j) = axis.cross(point_W - frames.X_WL[j].translation());
    J.block<3, 1>(3, j) = axis;
  }
  return J;
}

}  // namespace simrip
