// SimRip — the user's body in the plant's ODE world: the head as a bodiless sphere that is
// placed each step (nothing on the table reaches it), and the hand as one rigid body (palm
// and hanging fingers) driven by a force-limited servo, so it moves objects only by contact.
#pragma once

#include <Eigen/Geometry>
#include <ode/ode.h>

#include "plant/plant_config.hpp"
#include "plant/user_script.hpp"

namespace simrip {

class UserBody {
 public:
  UserBody(dWorldID world, dSpaceID space, const UserSpec& spec, double gravity);

  //! Before a step: places the head and applies this step's servo force to the hand.
  void Drive(const UserCommand& command);

  Eigen::Vector3d head() const;
  Eigen::Isometry3d hand_pose() const;  //!< X_W(hand): origin at the palm's centre, +x the pulling direction
  Eigen::Vector3d hand_velocity() const;

 private:
  UserSpec spec_;
  double gravity_;
  dGeomID head_ = nullptr;
  dBodyID hand_ = nullptr;
};

}  // namespace simrip
