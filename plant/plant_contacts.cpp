// SimRip — the plant's collision pass.
#include "plant/plant_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace simrip {
namespace {

constexpr int kMaxContactsPerPair = 4;
//! A contact whose normal is within about 45 degrees of the pinch axis presses on the pad.
constexpr double kPadCosine = 0.7;

//! The part of a pair that touches its object, if the pair is the robot or the user's hand on
//! an object. Objects have the largest keys, so an object paired with anything else is b.
std::optional<ContactPart> TouchingPart(const GeomPair& pair) {
  if (!PlantKey::IsObject(pair.key_b) || PlantKey::IsObject(pair.key_a)) return std::nullopt;
  if (PlantKey::IsFinger(pair.key_a)) return ContactPart::kFinger;
  if (PlantKey::IsArm(pair.key_a)) return ContactPart::kArm;
  if (PlantKey::IsUserHand(pair.key_a)) return ContactPart::kHand;
  return std::nullopt;
}

//! The robot's part in a pair of the robot and the user's hand, whose keys are lower.
std::optional<ContactPart> RobotPartOnUser(const GeomPair& pair) {
  if (!PlantKey::IsUserHand(pair.key_a)) return std::nullopt;
  if (PlantKey::IsFinger(pair.key_b)) return ContactPart::kFinger;
  if (PlantKey::IsArm(pair.key_b)) return ContactPart::kArm;
  return std::nullopt;
}

}  // namespace

PlantContacts::PlantContacts(dWorldID world, dSpaceID space, const PlantConfig& config)
    : world_(world), space_(space), config_(config), group_(dJointGroupCreate(0)) {}

PlantContacts::~PlantContacts() { dJointGroupDestroy(group_); }

void PlantContacts::Collide() {
  const auto pairs = NearPairsInKeyOrder(space_, [](const GeomPair& pair) {
    if (dGeomGetBody(pair.a) == nullptr && dGeomGetBody(pair.b) == nullptr) return false;
    // The arm does not collide with itself: its joints and stops keep its parts apart.
    if (PlantKey::IsArm(pair.key_a) && PlantKey::IsArm(pair.key_b)) return false;
    // The user's head is only placed, past the table's edge where nothing reaches it.
    return pair.key_a != PlantKey::kUserHead && pair.key_b != PlantKey::kUserHead;
  });
  touches_.clear();
  user_touches_.clear();
  for (const GeomPair& pair : pairs) Collide(pair);
}

void PlantContacts::Collide(const GeomPair& candidate) {
  std::array<dContact, kMaxContactsPerPair> contacts{};
  const int count = dCollide(candidate.a, candidate.b, kMaxContactsPerPair, &contacts[0].geom, sizeof(dContact));
  if (count == 0) return;
  if (const std::optional<ContactPart> part = TouchingPart(candidate)) {
    const ObjectTouch touch{static_cast<PlantObjectIndex>(candidate.key_b - PlantKey::kFirstObject), *part};
    if (std::find(touches_.begin(), touches_.end(), touch) == touches_.end()) touches_.push_back(touch);
  }
  if (const std::optional<ContactPart> part = RobotPartOnUser(candidate)) {
    auto touch = std::find_if(user_touches_.begin(), user_touches_.end(), [&](const UserTouch& t) { return t.part == *part; });
    if (touch == user_touches_.end()) touch = user_touches_.insert(user_touches_.end(), UserTouch{0, *part, 0.0, 0.0});
    for (int i = 0; i < count; ++i) {
      // ODE's normal points into the first geom, the hand: from the robot toward it.
      const dContactGeom& g = contacts[i].geom;
      const Eigen::Vector3d normal(g.normal[0], g.normal[1], g.normal[2]);
      const auto velocity = [&](dGeomID geom) {
        dVector3 v;
        dBodyGetPointVel(dGeomGetBody(geom), g.pos[0], g.pos[1], g.pos[2], v);
        return Eigen::Vector3d(v[0], v[1], v[2]);
      };
      touch->robot_speed = std::max(touch->robot_speed, velocity(candidate.b).dot(normal));
      touch->hand_speed = std::max(touch->hand_speed, -velocity(candidate.a).dot(normal));
    }
  }
  const bool finger_on_object = PlantKey::IsFinger(candidate.key_a) && PlantKey::IsObject(candidate.key_b);
  const bool welded = finger_on_object && welded_ == candidate.key_b - PlantKey::kFirstObject;
  // Rubber finger pads and the user's skin grip alike.
  const bool any_finger = PlantKey::IsFinger(candidate.key_a) || PlantKey::IsFinger(candidate.key_b) ||
                          PlantKey::IsUserHand(candidate.key_a) || PlantKey::IsUserHand(candidate.key_b);
  const bool rolls = dGeomGetClass(candidate.a) == dSphereClass || dGeomGetClass(candidate.b) == dSphereClass;
  for (int i = 0; i < count; ++i) {
    dContact& c = contacts[i];
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    if (rolls) c.surface.mode |= dContactRolling;
    c.surface.mu = welded ? 0.0 : any_finger ? config_.finger_friction : config_.friction;
    c.surface.rho = config_.rolling_friction;
    c.surface.soft_erp = config_.soft_erp;
    c.surface.soft_cfm = config_.soft_cfm;
    dJointID joint = dJointCreateContact(world_, group_, &c);
    dJointAttach(joint, dGeomGetBody(candidate.a), dGeomGetBody(candidate.b));
    if (finger_on_object) {
      dJointFeedback& feedback = feedback_.emplace_back();
      dJointSetFeedback(joint, &feedback);
      const int finger = static_cast<int>(candidate.key_a - PlantKey::kFirstFinger);
      const auto object = static_cast<PlantObjectIndex>(candidate.key_b - PlantKey::kFirstObject);
      const Eigen::Vector3d normal(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2]);
      const dReal* r = dGeomGetRotation(candidate.a);
      const Eigen::Vector3d pinch_axis(r[1], r[5], r[9]);  // the finger's y: toward the other
      finger_contacts_.push_back({finger, object, &feedback, normal, std::abs(normal.dot(pinch_axis)) > kPadCosine});
    }
  }
}

std::vector<FingerLoad> PlantContacts::FingerLoadsAndClear() {
  std::vector<FingerLoad> loads;
  for (const FingerContact& contact : finger_contacts_) {
    const Eigen::Vector3d f(contact.feedback->f1[0], contact.feedback->f1[1], contact.feedback->f1[2]);
    auto load = std::find_if(loads.begin(), loads.end(), [&](const FingerLoad& l) {
      return l.finger == contact.finger && l.object == contact.object;
    });
    if (load == loads.end()) load = loads.insert(loads.end(), FingerLoad{contact.finger, contact.object, 0.0, 0.0});
    const double pressed = std::abs(f.dot(contact.normal));
    load->force += pressed;
    if (contact.through_pad) load->squeeze += pressed;
  }
  finger_contacts_.clear();
  feedback_.clear();
  dJointGroupEmpty(group_);
  return loads;
}

}  // namespace simrip
