// SimRip — the user's body: a PD servo on the hand's position with the hand's weight carried,
// the force clipped so a blocked hand pushes hard but not without bound.
#include "plant/user_body.hpp"

#include <cmath>

#include "plant/plant_contacts.hpp"

namespace simrip {
namespace {

void SetYaw(dBodyID body, double yaw) {
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, yaw);
  dBodySetRotation(body, R);
}

}  // namespace

UserBody::UserBody(dWorldID world, dSpaceID space, const UserSpec& spec, double gravity)
    : spec_(spec), gravity_(gravity) {
  head_ = dCreateSphere(space, spec.head_radius);
  dGeomSetPosition(head_, spec.head_x, spec.seat_y, spec.head_z);
  TagGeom(head_, PlantKey::kUserHead);

  hand_ = dBodyCreate(world);
  const Eigen::Vector3d& p = spec.palm_size;
  const Eigen::Vector3d& f = spec.fingers_size;
  // Mass as one box the size of the palm: the servo, not the inertia, decides how it moves.
  dMass mass;
  dMassSetBoxTotal(&mass, spec.hand_mass, p.x(), p.y(), p.z());
  dBodySetMass(hand_, &mass);
  dGeomID palm = dCreateBox(space, p.x(), p.y(), p.z());
  dGeomSetBody(palm, hand_);
  TagGeom(palm, PlantKey::kUserPalm);
  dGeomID fingers = dCreateBox(space, f.x(), f.y(), f.z());
  dGeomSetBody(fingers, hand_);
  dGeomSetOffsetPosition(fingers, -(p.x() + f.x()) / 2.0, 0.0, p.z() / 2.0 - f.z() / 2.0);
  TagGeom(fingers, PlantKey::kUserFingers);
  dBodySetPosition(hand_, spec.hand_rest.x(), spec.hand_rest.y(), spec.hand_rest.z());
  SetYaw(hand_, spec.hand_yaw);
}

void UserBody::Drive(const UserCommand& command) {
  dGeomSetPosition(head_, command.head_W.x(), command.head_W.y(), command.head_W.z());
  const HandCommand& c = command.hand;
  // The wrist holds the hand level and turned as scripted: its orientation is set, not
  // servoed, which keeps contact torques from tipping the palm.
  SetYaw(hand_, c.yaw);
  dBodySetAngularVel(hand_, 0, 0, 0);
  const double m = spec_.hand_mass;
  const double w = spec_.hand_bandwidth;
  const Eigen::Vector3d p = hand_pose().translation();
  const Eigen::Vector3d v = hand_velocity();
  Eigen::Vector3d force = m * (w * w * (c.target - p) + 2.0 * w * (c.velocity - v));
  if (c.press) force.z() = -*c.press - m * 2.0 * w * v.z();
  if (force.norm() > spec_.hand_max_force) force *= spec_.hand_max_force / force.norm();
  force.z() += m * gravity_;
  dBodyAddForce(hand_, force.x(), force.y(), force.z());
}

Eigen::Vector3d UserBody::head() const {
  const dReal* p = dGeomGetPosition(head_);
  return {p[0], p[1], p[2]};
}

Eigen::Isometry3d UserBody::hand_pose() const {
  const dReal* p = dBodyGetPosition(hand_);
  const dReal* r = dBodyGetRotation(hand_);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return X;
}

Eigen::Vector3d UserBody::hand_velocity() const {
  const dReal* v = dBodyGetLinearVel(hand_);
  return {v[0], v[1], v[2]};
}

}  // namespace simrip
