// SimRip — the finger pads' static friction on a held object, as a weld between the hand and
// the object. ODE's box-on-box contacts, a handful of points rebuilt every step, let a pinched
// block creep out of the fingers at a rate that grows with the grip force (1 to 3 cm over a
// weighing); a ball, touched at one point per finger, does not creep. So while both fingers
// press one object the hand holds it fixed, and lets go the way friction would: when the load
// exceeds what the pads' friction can bear, when a finger no longer presses, or when the
// fingers open. The contacts stay: they carry the squeeze and the pressure the robot senses.
#pragma once

#include <optional>
#include <vector>

#include <ode/ode.h>

#include "plant/plant_contacts.hpp"

namespace simrip {

class GripWeld {
 public:
  //! `pad_friction`: the pads' coefficient of friction on objects.
  GripWeld(dWorldID world, double pad_friction) : world_(world), pad_friction_(pad_friction) {}
  ~GripWeld() { Release(); }
  GripWeld(const GripWeld&) = delete;
  GripWeld& operator=(const GripWeld&) = delete;

  //! After a step: holds, keeps or lets go of an object given the step's finger loads and the
  //! gripper's commanded force (+ closes). `hand` is the body the fingers slide on.
  void Update(const std::vector<FingerLoad>& loads, double commanded_force, dBodyID hand,
              const std::vector<dBodyID>& objects);
  //! Lets go (an object moved by hand, or the plant going away).
  void Release();
  std::optional<PlantObjectIndex> held() const { return held_; }

 private:
  //! The weaker finger's squeeze on `object` through its pad; 0 when either finger does not
  //! press it from the side (fingertips pressing down on a top hold nothing).
  static double Pinch(const std::vector<FingerLoad>& loads, PlantObjectIndex object);
  bool Overloaded(double pinch) const;

  dWorldID world_;
  double pad_friction_;
  std::optional<PlantObjectIndex> held_;
  dJointID weld_ = nullptr;
  dJointFeedback load_{};
};

}  // namespace simrip
