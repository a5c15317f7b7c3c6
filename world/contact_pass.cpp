#include "world/contact_pass.hpp"

#include <algorithm>
#include <array>

namespace simrip {
namespace {

constexpr int kMaxContactsPerPair = 4;

bool IsDynamic(dGeomID geom) {
  dBodyID body = dGeomGetBody(geom);
  return body != nullptr && !dBodyIsKinematic(body);
}

//! Kinematic bodies count as awake: their contacts wake what they touch.
bool IsAwake(dGeomID geom) {
  dBodyID body = dGeomGetBody(geom);
  return body != nullptr && dBodyIsEnabled(body);
}

bool IsObject(std::uint64_t key) { return key >= GeomKey::kFirstObject; }

bool IsSphere(dGeomID geom) { return dGeomGetClass(geom) == dSphereClass; }

}  // namespace

ContactPass::ContactPass(dWorldID world, dSpaceID space, dJointGroupID group, const WorldModel& model)
    : world_(world), space_(space), group_(group), model_(model) {}

void ContactPass::Run() {
  const auto pairs = NearPairsInKeyOrder(space_, [](const GeomPair& pair) {
    if (!IsDynamic(pair.a) && !IsDynamic(pair.b)) return false;  // static and kinematic geoms push nothing
    return IsAwake(pair.a) || IsAwake(pair.b);                   // sleepers lie still; a contact would wake them
  });
  for (const GeomPair& pair : pairs) Collide(pair);
}

void ContactPass::Collide(const GeomPair& candidate) {
  std::array<dContact, kMaxContactsPerPair> contacts{};
  const int count = dCollide(candidate.a, candidate.b, kMaxContactsPerPair, &contacts[0].geom,
                             sizeof(dContact));
  if (count == 0) return;
  dBodyID body_a = dGeomGetBody(candidate.a);
  dBodyID body_b = dGeomGetBody(candidate.b);
  // Only balls roll; rolling-friction rows elsewhere would cost solver time for nothing.
  const bool rolls = IsSphere(candidate.a) || IsSphere(candidate.b);
  for (int i = 0; i < count; ++i) {
    dContact& c = contacts[i];
    c.surface.mode = dContactBounce | dContactSoftERP | dContactSoftCFM | dContactApprox1;
    if (rolls) c.surface.mode |= dContactRolling;
    c.surface.mu = model_.friction;
    c.surface.rho = model_.rolling_friction;  // rolling only: spinning in place needs no row
    c.surface.bounce = model_.bounce;
    c.surface.bounce_vel = model_.bounce_min_speed;
    c.surface.soft_erp = model_.soft_erp;
    c.surface.soft_cfm = model_.soft_cfm;
    dJointAttach(dJointCreateContact(world_, group_, &c), body_a, body_b);
  }
  if (IsObject(candidate.key_a) && IsObject(candidate.key_b)) {
    const dReal* va = dBodyGetLinearVel(body_a);
    const dReal* vb = dBodyGetLinearVel(body_b);
    const dReal* n = contacts[0].geom.normal;
    const double closing = (va[0] - vb[0]) * n[0] + (va[1] - vb[1]) * n[1] + (va[2] - vb[2]) * n[2];
    const auto first = static_cast<ObjectId>(candidate.key_a - GeomKey::kFirstObject);
    const auto second = static_cast<ObjectId>(candidate.key_b - GeomKey::kFirstObject);
    touches_.push_back({{first, second}, std::abs(closing)});
  }
}

std::vector<std::pair<ObjectId, ObjectId>> ContactPass::touching_pairs() const {
  std::vector<std::pair<ObjectId, ObjectId>> pairs;
  pairs.reserve(touches_.size());
  for (const ObjectTouch& touch : touches_) pairs.push_back(touch.pair);
  return pairs;  // already sorted: candidates were
}

}  // namespace simrip
