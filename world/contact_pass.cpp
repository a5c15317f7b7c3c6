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

//! Enables a sleeping dynamic body; whether it slept.
bool Wake(dGeomID geom) {
  dBodyID body = dGeomGetBody(geom);
  if (!IsDynamic(geom) || dBodyIsEnabled(body)) return false;
  dBodyEnable(body);
  return true;
}

bool IsSphere(dGeomID geom) { return dGeomGetClass(geom) == dSphereClass; }

}  // namespace

ContactPass::ContactPass(dWorldID world, dSpaceID space, dJointGroupID group, const WorldModel& model)
    : world_(world), space_(space), group_(group), model_(model) {}

void ContactPass::Run() {
  const auto pairs = NearPairsInKeyOrder(space_, [](const GeomPair& pair) {
    return IsDynamic(pair.a) || IsDynamic(pair.b);  // static and kinematic geoms push nothing
  });
  // Sleepers lie still, and a pair of them needs no contact. But the step's solver wakes a
  // sleeper that an awake body touches; woken here first, it keeps its contacts with what lies
  // under it, where else it would fall for a step and be thrown back up.
  std::vector<bool> collided(pairs.size(), false);
  for (bool woke = true; woke;) {
    woke = false;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const GeomPair& pair = pairs[i];
      if (collided[i] || !(IsAwake(pair.a) || IsAwake(pair.b))) continue;
      collided[i] = true;
      if (Collide(pair) && model_.wake_touched_sleepers) woke = Wake(pair.a) | Wake(pair.b) | woke;
    }
  }
  std::sort(touches_.begin(), touches_.end(),
            [](const ObjectTouch& x, const ObjectTouch& y) { return x.pair < y.pair; });
}

bool ContactPass::Collide(const GeomPair& candidate) {
  std::array<dContact, kMaxContactsPerPair> contacts{};
  const int count = dCollide(candidate.a, candidate.b, kMaxContactsPerPair, &contacts[0].geom,
                             sizeof(dContact));
  if (count == 0) return false;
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
  return true;
}

std::vector<std::pair<ObjectId, ObjectId>> ContactPass::touching_pairs() const {
  std::vector<std::pair<ObjectId, ObjectId>> pairs;
  pairs.reserve(touches_.size());
  for (const ObjectTouch& touch : touches_) pairs.push_back(touch.pair);
  return pairs;  // already sorted
}

}  // namespace simrip
