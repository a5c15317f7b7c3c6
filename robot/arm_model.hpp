// SimRip — Ripley's body as data: joints, links, head, camera mount and gripper.
// The mental model's self-image (world/world_model.hpp) takes its geometry from here: base on
// a post at (-0.55, 0, 0.10), seven links along their local +z, joint axes z,y,z,y,z,y,z from the base's
// yaw, and a head box on the last link whose local +x is the gaze.
#pragma once

#include <array>

#include <Eigen/Geometry>

namespace simrip {

inline constexpr int kArmJoints = 7;

//! The workspace the arm is built for, W metres: the robot's half of the table and its middle,
//! where the user's hand reaches too. The arm touches, grasps from above and puts anywhere in
//! it, and the head camera looks at every point of it.
inline constexpr double kWorkspaceXMin = -0.40, kWorkspaceXMax = 0.20, kWorkspaceHalfY = 0.45;
using JointVector = Eigen::Matrix<double, kArmJoints, 1>;

struct JointSpec {
  Eigen::Vector3d axis;     //!< in the link's own frame: UnitZ (yaw/roll) or UnitY (pitch)
  double min_angle = 0.0;   //!< radians
  double max_angle = 0.0;   //!< radians
  double max_torque = 0.0;  //!< newton-metres the actuator can give
};

struct LinkSpec {
  double length = 0.0;  //!< along the link's local +z
  double radius = 0.0;  //!< a solid cylinder
  double mass = 0.0;    //!< kg, uniform
};

//! The camera in the head frame H. Camera frame C: +z the optical axis (H's +x, the gaze),
//! +x image right (H's -y), +y image down (H's -z, so image up points out along the arm).
struct CameraMount {
  Eigen::Isometry3d X_HC = Eigen::Isometry3d::Identity();
  double horizontal_fov = 1.0;  //!< radians
};

//! Two box fingers on the head's +z face, sliding along H's y toward each other. They are
//! driven as one parallel gripper: each finger's drive moves it at a bounded speed with at
//! most the commanded force, and a stiff link keeps the two equally far in, so what they hold
//! stays centred between them.
struct GripperSpec {
  Eigen::Vector3d finger_size{0.03, 0.01, 0.06};  //!< x (width), y (thickness), z (length)
  double finger_mass = 0.02;  //!< kg each
  double max_opening = 0.10;  //!< gap between the fingers' inner faces, fully open
  double min_opening = 0.0;   //!< fully closed: the inner faces meet
  double max_force = 15.0;    //!< newtons per finger
  double speed = 0.15;        //!< m/s each finger travels when free
  double link_stiffness = 400.0;  //!< N/m per metre one finger is further in than the other
  double link_damping = 2.0;      //!< N s/m on their difference in speed
};

struct ArmModel {
  //! The base joint's position in W, on a 10 cm post 0.10 m beside the table's edge; the arm
  //! stands along +z.
  Eigen::Vector3d base{-0.55, 0.0, 0.10};
  std::array<JointSpec, kArmJoints> joints;
  std::array<LinkSpec, kArmJoints> links;
  Eigen::Vector3d head_size{0.10, 0.14, 0.08};  //!< x gaze, y, z along the last link
  double head_mass = 0.3;
  CameraMount camera;
  GripperSpec gripper;
  double gravity = 9.81;  //!< m/s², pulling along -z of W

  //! The reference Ripley: geometry of the self-image, masses and limits chosen for a small arm.
  static ArmModel Ripley();

  //! Gap between the fingers' centres along H's y when the inner faces are `opening` apart.
  double FingerCentreSpacing(double opening) const { return opening + gripper.finger_size.y(); }
  //! Distance from the head's centre to the grasp point along H's +z (the fingers' middle).
  double GraspOffset() const { return head_size.z() / 2.0 + gripper.finger_size.z() / 2.0; }
  //! Total length from the base joint to the fingertips, when straight.
  double StraightLength() const;
  //! Clamps each angle into its joint's limits.
  JointVector Clamp(const JointVector& q) const;
  bool WithinLimits(const JointVector& q) const;
};

}  // namespace simrip
