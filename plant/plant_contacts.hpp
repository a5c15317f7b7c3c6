// SimRip — the plant's collision pass: pairs collided in key order (world/ordered_pairs.hpp:
// ODE's spaces list geoms in an order that depends on history), contact joints with feedback
// on the fingers so their pressure on objects can be sensed.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <ode/ode.h>

#include "plant/plant.hpp"
#include "plant/plant_config.hpp"
#include "world/ordered_pairs.hpp"

namespace simrip {

namespace PlantKey {
inline constexpr std::uint64_t kTable = 1;
inline constexpr std::uint64_t kFloor = 2;
inline constexpr std::uint64_t kUserHead = 3;
inline constexpr std::uint64_t kUserPalm = 4;
inline constexpr std::uint64_t kUserFingers = 5;
inline constexpr std::uint64_t kFirstArm = 10;  //!< links 10..16, head 17
inline constexpr std::uint64_t kFirstFinger = 18;  //!< 18, 19
inline constexpr std::uint64_t kFirstObject = 100;
inline bool IsArm(std::uint64_t key) { return key >= kFirstArm && key < kFirstObject; }
inline bool IsFinger(std::uint64_t key) { return key == kFirstFinger || key == kFirstFinger + 1; }
inline bool IsUserHand(std::uint64_t key) { return key == kUserPalm || key == kUserFingers; }
inline bool IsObject(std::uint64_t key) { return key >= kFirstObject; }
}  // namespace PlantKey

//! An object touched by a part during one step.
struct ObjectTouch {
  PlantObjectIndex object;
  ContactPart part;
  bool operator==(const ObjectTouch&) const = default;
};

//! A finger's normal force on one object over one step.
struct FingerLoad {
  int finger;  //!< 0: the +y finger, 1: the −y one
  PlantObjectIndex object;
  double force;    //!< N
  double squeeze;  //!< N of it through the pad, along the pinch axis (not the fingertip)
};

class PlantContacts {
 public:
  PlantContacts(dWorldID world, dSpaceID space, const PlantConfig& config);
  ~PlantContacts();

  //! Finds this step's contacts and adds their joints.
  void Collide();
  //! After the step: each finger's summed normal force on each object it touches, in the
  //! order first touched. Then drops the contacts.
  std::vector<FingerLoad> FingerLoadsAndClear();
  //! The object the hand holds welded (plant/grip_weld.hpp), if any: its pads' contacts carry
  //! only the squeeze, so the weld alone bears the load.
  void SetWelded(std::optional<PlantObjectIndex> object) { welded_ = object; }
  //! The objects the robot or the user's hand touches in this step's contacts, each pair once,
  //! in key order. Only observed: nothing here changes the contacts' joints.
  const std::vector<ObjectTouch>& touches() const { return touches_; }
  //! The robot's parts (finger, arm) touching the user's hand in this step's contacts, each
  //! once, with the speeds at which it and the hand met (step left 0).
  const std::vector<UserTouch>& user_touches() const { return user_touches_; }

 private:
  struct FingerContact {
    int finger;
    PlantObjectIndex object;
    dJointFeedback* feedback;
    Eigen::Vector3d normal;
    bool through_pad;  //!< the normal runs along the pinch axis
  };
  void Collide(const GeomPair& candidate);

  dWorldID world_;
  dSpaceID space_;
  const PlantConfig& config_;
  dJointGroupID group_;
  std::deque<dJointFeedback> feedback_;  //!< stable addresses while ODE writes into them
  std::vector<FingerContact> finger_contacts_;
  std::vector<ObjectTouch> touches_;
  std::vector<UserTouch> user_touches_;
  std::optional<PlantObjectIndex> welded_;
};

}  // namespace simrip
