// SimRip — gravity and inertia from the model's masses, via each body's Jacobian.
#include "robot/dynamics.hpp"

#include "robot/kinematics.hpp"

namespace simrip {
namespace {

double HeadAndFingersMass(const ArmModel& model) { return model.head_mass + 2.0 * model.gripper.finger_mass; }

//! The head-and-fingers centre of mass, in H.
Eigen::Vector3d HeadCentreOfMass(const ArmModel& model) {
  const double fingers = 2.0 * model.gripper.finger_mass;
  const double z = model.GraspOffset();  // each finger's centre is level with the grasp point
  return Eigen::Vector3d(0.0, 0.0, fingers * z / HeadAndFingersMass(model));
}

//! Where a load `beyond_grasp` past the grasp point hangs.
Eigen::Vector3d LoadPoint(const ArmFrames& f, double beyond_grasp) { return f.grasp_W + beyond_grasp * f.approach(); }

}  // namespace

JointVector GravityTorques(const ArmModel& model, const JointVector& q, const Payload& payload) {
  const ArmFrames f = ForwardKinematics(model, q);
  const Eigen::Vector3d up(0.0, 0.0, model.gravity);
  JointVector tau = JointVector::Zero();
  for (int i = 0; i < kArmJoints; ++i) {
    tau += PointJacobian(f, f.link_centre_W[i], i).topRows<3>().transpose() * (model.links[i].mass * up);
  }
  const Eigen::Vector3d head_com = f.X_WH * HeadCentreOfMass(model);
  tau += PointJacobian(f, head_com).topRows<3>().transpose() * (HeadAndFingersMass(model) * up);
  if (payload.kg != 0.0) {
    tau += PointJacobian(f, LoadPoint(f, payload.beyond_grasp)).topRows<3>().transpose() * (payload.kg * up);
  }
  return tau;
}

JointVector UnitLoadTorques(const ArmModel& model, const JointVector& q, double beyond_grasp) {
  const ArmFrames f = ForwardKinematics(model, q);
  return PointJacobian(f, LoadPoint(f, beyond_grasp)).topRows<3>().transpose() * Eigen::Vector3d(0.0, 0.0, model.gravity);
}

Eigen::Matrix<double, kArmJoints, kArmJoints> MassMatrix(const ArmModel& model, const JointVector& q,
                                                         const Payload& payload) {
  const ArmFrames f = ForwardKinematics(model, q);
  Eigen::Matrix<double, kArmJoints, kArmJoints> M = Eigen::Matrix<double, kArmJoints, kArmJoints>::Zero();
  auto add = [&](double mass, const Eigen::Matrix3d& inertia_body, const Eigen::Matrix3d& R_WB,
                 const Eigen::Vector3d& com_W, int link) {
    const auto J = PointJacobian(f, com_W, link);
    const Eigen::Matrix3d I_W = R_WB * inertia_body * R_WB.transpose();
    M += mass * J.topRows<3>().transpose() * J.topRows<3>() + J.bottomRows<3>().transpose() * I_W * J.bottomRows<3>();
  };
  for (int i = 0; i < kArmJoints; ++i) {
    const LinkSpec& l = model.links[i];
    const double across = l.mass * (3.0 * l.radius * l.radius + l.length * l.length) / 12.0;
    const double along = l.mass * l.radius * l.radius / 2.0;
    add(l.mass, Eigen::Vector3d(across, across, along).asDiagonal(), f.X_WL[i].linear(), f.link_centre_W[i], i);
  }
  const Eigen::Vector3d& s = model.head_size;
  const double m = HeadAndFingersMass(model);
  // The fingers' own inertia is small beside the head's; a box of the combined mass stands in.
  const Eigen::Vector3d box(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                            s.x() * s.x() + s.y() * s.y());
  add(m, (m / 12.0 * box).asDiagonal(), f.X_WH.linear(), f.X_WH * HeadCentreOfMass(model), kArmJoints - 1);
  if (payload.kg != 0.0) {
    add(payload.kg, Eigen::Matrix3d::Zero(), f.X_WH.linear(), LoadPoint(f, payload.beyond_grasp), kArmJoints - 1);
  }
  return M;
}

}  // namespace simrip
