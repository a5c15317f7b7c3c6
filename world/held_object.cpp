#include "world/held_object.hpp"

#include <algorithm>
#include <cmath>

#include "robot/kinematics.hpp"
#include "world/self_image.hpp"

namespace simrip {

GraspFrame GraspFrameOf(const ArmModel& arm, const RobotReading& reading) {
  const ArmFrames frames = ForwardKinematics(arm, SensedAngles(reading));
  return {frames.grasp_W, frames.X_WH.linear()};
}

Eigen::Vector3d CarriedCentre(const ArmModel& arm, const GraspFrame& before, const GraspFrame& now,
                              const Eigen::Vector3d& centre_before) {
  Eigen::Vector3d in_fingers = before.rotation.transpose() * (centre_before - before.point);
  const Eigen::Vector3d& finger = arm.gripper.finger_size;
  in_fingers.x() = std::clamp(in_fingers.x(), -finger.x() / 2.0, finger.x() / 2.0);
  in_fingers.y() = 0.0;  // closing fingers centre what they hold between them
  in_fingers.z() = std::clamp(in_fingers.z(), -finger.z() / 2.0, finger.z() / 2.0);
  return now.point + now.rotation * in_fingers;
}

double RestingCentreZ(const WorldModel& model, std::span<const dGeomID> others, const ObjectProperties& properties,
                      const Eigen::Vector3d& centre) {
  const double half = properties.shape == Shape::kBall ? properties.radius : properties.size[2] / 2.0;
  const double x = centre.x(), y = centre.y(), from_z = centre.z() + half;
  const bool over_table = std::fabs(x) <= model.table_size[0] / 2.0 && std::fabs(y) <= model.table_size[1] / 2.0;
  double top = over_table ? 0.0 : model.floor_z;
  if (from_z <= top) return top + half;
  dGeomID ray = dCreateRay(nullptr, from_z - top);
  dGeomRaySet(ray, x, y, from_z, 0.0, 0.0, -1.0);
  for (dGeomID other : others) {
    dContactGeom hit;
    if (dCollide(ray, other, 1, &hit, sizeof(dContactGeom)) > 0) top = std::max(top, hit.pos[2]);
  }
  dGeomDestroy(ray);
  return top + half;
}

}  // namespace simrip
