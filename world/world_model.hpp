// SimRip — the fixed description of the mental model's world (MuJoCo's mjModel).
// Everything here is constant for an episode and stored with it, so a query rebuilds the
// very world that recorded the episode.
#pragma once

#include <array>
#include <chrono>

#include "world/tick_input.hpp"
#include "world/types.hpp"

namespace simrip {

//! Ripley's geometry (robot/arm_model.hpp) in the world model's terms: the defaults of the
//! self-image, so it follows the arm it stands for (world/self_image.cpp).
struct SelfImageGeometry {
  Vec3 base;
  std::array<double, kJointCount> link_lengths;
  double link_radius;
  Vec3 head_size;
};
const SelfImageGeometry& RipleyGeometry();

struct WorldModel {
  std::chrono::nanoseconds dt{std::chrono::milliseconds(10)};  //!< one tick
  double gravity = -9.81;

  Vec3 table_size{0.9, 1.2, 0.05};  //!< x toward the user, y to the robot's left; top at z=0
  double floor_z = -0.75;           //!< objects that fall off the table land here

  // Contact surface and solver.
  double friction = 0.6;
  double bounce = 0.3;
  double bounce_min_speed = 0.05;
  double soft_erp = 0.2;
  double soft_cfm = 1e-5;
  double rolling_friction = 0.0005;  //!< ODE's rho: balls roll to a stop in finite time
  double linear_damping = 0.001;     //!< air
  double angular_damping = 0.001;
  int solver_iterations = 20;
  //! Steps in which objects touch one another use ODE's exact solver, the others QuickStep:
  //! under QuickStep's iterations a pile rocks by millimetres a second and never comes to rest.
  //! False in episodes recorded before it (model format 2), which re-simulate as they ran.
  bool exact_step_on_contact = true;
  //! A sleeper an awake body touches is woken before the step, with its contacts: the solver
  //! would wake it anyway, and without the contact under it, it fell a step and bounced back,
  //! a started and a stopped motion of an object at rest. False in episodes recorded before it
  //! (model formats 2 and 3), which re-simulate as they ran.
  bool wake_touched_sleepers = true;

  // Objects at rest sleep (are left out of the solver) until touched or observed moving;
  // ODE's own auto-disable keeps counters a snapshot cannot hold, so SimRip decides itself.
  double sleep_speed = 0.005;  //!< m/s
  double sleep_spin = 0.2;     //!< rad/s
  int sleep_ticks = 20;        //!< this many ticks below both, then asleep

  // The robot's self-image: base pose, then one link per joint along its local +z.
  Vec3 robot_base = RipleyGeometry().base;
  std::array<double, kJointCount> link_lengths = RipleyGeometry().link_lengths;
  double link_radius = RipleyGeometry().link_radius;
  Vec3 head_size = RipleyGeometry().head_size;

  double user_head_radius = 0.1;

  // Event thresholds (hysteresis between starting and stopping).
  double moving_start_speed = 0.03;  //!< m/s
  double moving_stop_speed = 0.01;   //!< m/s
  double collision_min_speed = 0.05; //!< m/s, relative normal speed at first contact
  double user_moved_distance = 0.10; //!< m since the last user_moved event

  bool operator==(const WorldModel&) const = default;

  double dt_seconds() const { return std::chrono::duration<double>(dt).count(); }
};

}  // namespace simrip
