// SimRip — the plant's collision pass.
#include "plant/plant_contacts.hpp"

#include <algorithm>
#include <cmath>

namespace simrip {
namespace {

constexpr int kMaxContactsPerPair = 4;

std::uint64_t KeyOf(dGeomID geom) { return reinterpret_cast<std::uintptr_t>(dGeomGetData(geom)); }

}  // namespace

void TagPlantGeom(dGeomID geom, std::uint64_t key) {
  dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::uintptr_t>(key)));
}

PlantContacts::PlantContacts(dWorldID world, dSpaceID space, const PlantConfig& config)
    : world_(world), space_(space), config_(config), group_(dJointGroupCreate(0)) {}

PlantContacts::~PlantContacts() { dJointGroupDestroy(group_); }

void PlantContacts::OnNear(void* self, dGeomID a, dGeomID b) {
  if (dGeomGetBody(a) == nullptr && dGeomGetBody(b) == nullptr) return;
  std::uint64_t key_a = KeyOf(a), key_b = KeyOf(b);
  // The arm does not collide with itself: its joints and stops keep its parts apart.
  if (PlantKey::IsArm(key_a) && PlantKey::IsArm(key_b)) return;
  // The user's head is only placed, past the table's edge where nothing reaches it.
  if (key_a == PlantKey::kUserHead || key_b == PlantKey::kUserHead) return;
  if (key_a > key_b) {
    std::swap(a, b);
    std::swap(key_a, key_b);
  }
  static_cast<PlantContacts*>(self)->candidates_.push_back({key_a, key_b, a, b});
}

void PlantContacts::Collide() {
  dSpaceCollide(space_, this, &PlantContacts::OnNear);
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& x, const Candidate& y) {
    return std::pair(x.key_a, x.key_b) < std::pair(y.key_a, y.key_b);
  });
  for (const Candidate& candidate : candidates_) Collide(candidate);
  candidates_.clear();
}

void PlantContacts::Collide(const Candidate& candidate) {
  std::array<dContact, kMaxContactsPerPair> contacts{};
  const int count = dCollide(candidate.a, candidate.b, kMaxContactsPerPair, &contacts[0].geom, sizeof(dContact));
  if (count == 0) return;
  const bool finger_on_object = PlantKey::IsFinger(candidate.key_a) && PlantKey::IsObject(candidate.key_b);
  // Rubber finger pads and the user's skin grip alike.
  const bool any_finger = PlantKey::IsFinger(candidate.key_a) || PlantKey::IsFinger(candidate.key_b) ||
                          PlantKey::IsUserHand(candidate.key_a) || PlantKey::IsUserHand(candidate.key_b);
  const bool rolls = dGeomGetClass(candidate.a) == dSphereClass || dGeomGetClass(candidate.b) == dSphereClass;
  for (int i = 0; i < count; ++i) {
    dContact& c = contacts[i];
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    if (rolls) c.surface.mode |= dContactRolling;
    c.surface.mu = any_finger ? config_.finger_friction : config_.friction;
    c.surface.rho = config_.rolling_friction;
    c.surface.soft_erp = config_.soft_erp;
    c.surface.soft_cfm = config_.soft_cfm;
    dJointID joint = dJointCreateContact(world_, group_, &c);
    dJointAttach(joint, dGeomGetBody(candidate.a), dGeomGetBody(candidate.b));
    if (finger_on_object) {
      dJointFeedback& feedback = feedback_.emplace_back();
      dJointSetFeedback(joint, &feedback);
      const int finger = static_cast<int>(candidate.key_a - PlantKey::kFirstFinger);
      finger_contacts_.push_back({finger, &feedback, Eigen::Vector3d(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2])});
    }
  }
}

std::array<double, 2> PlantContacts::FingerForcesAndClear() {
  std::array<double, 2> force{0.0, 0.0};
  for (const FingerContact& contact : finger_contacts_) {
    const Eigen::Vector3d f(contact.feedback->f1[0], contact.feedback->f1[1], contact.feedback->f1[2]);
    force[contact.finger] += std::abs(f.dot(contact.normal));
  }
  finger_contacts_.clear();
  feedback_.clear();
  dJointGroupEmpty(group_);
  return force;
}

}  // namespace simrip
