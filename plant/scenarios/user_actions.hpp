// SimRip — a scene's user actions as the hand's motions and the seat's moves in the plant's
// UserScript: waits, pushes, drags, hovers and walks to another seat.
#pragma once

#include <Eigen/Core>

#include "plant/scenarios/scene.hpp"
#include "plant/user_script.hpp"

namespace simrip {

//! The default user sitting at `seat`: the head there, the hand resting in front of them.
UserSpec UserSeatedAt(double seat);

//! Where the hand goes to drag `object` along `yaw`: fingers hooked behind it, palm on its top
//! (HandBehindBall, the object taken as a ball of its height).
Eigen::Vector3d DragHook(const UserSpec& spec, const SceneObject& object, double yaw);

//! Plays user actions into the plant's script, the hand's rest following the latest seat.
class UserActor {
 public:
  //! `spec` as the plant was built with it: the seat, and the hand's rest there.
  explicit UserActor(const UserSpec& spec);

  //! Appends `action`'s motions to the hand's queue; a seat move starts at once. `object` is the
  //! one a push or drag names, as the scene laid it out (ignored by the other kinds).
  void Perform(const SceneAction& action, const SceneObject* object, UserScript& user);

 private:
  void Drag(const SceneAction& action, const SceneObject& object, UserScript& user) const;
  void Push(const SceneAction& action, const SceneObject& object, UserScript& user) const;
  Eigen::Vector3d Rest() const;

  UserSpec spec_;
  double seat_;  //!< the latest seat the script walked to
};

}  // namespace simrip
