// SimRip — the ground-truth tabletop: an ODE world, separate from the mental model, holding
// the table, passive objects and Ripley as a dynamic arm driven only by joint torques.
// The robot's side talks to it through Step (actuator command in) and sensors (out); the
// true state is read through PlantTruth, which only tests and the scene's author use.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "plant/plant_config.hpp"
#include "plant/user_script.hpp"
#include "robot/body_io.hpp"

namespace simrip {

using PlantObjectIndex = int;  //!< order of AddObject, from 0

//! What touched an object: either gripper finger, any other part of the robot (links, head),
//! or the user's hand (palm or fingers).
enum class ContactPart : std::uint8_t { kFinger, kArm, kHand };

//! "finger", "arm" or "hand".
std::string_view ContactPartName(ContactPart part);

//! An object touched by one part on every step from first_step to last_step (counted as
//! Proprioception::tick: the first step is 1).
struct PlantContact {
  PlantObjectIndex object = 0;
  ContactPart part = ContactPart::kFinger;
  std::int64_t first_step = 0;
  std::int64_t last_step = 0;
};

//! A step in which the robot touched the user's hand, and which of them closed the gap: at
//! the contact points, how fast each moved toward the other along the contact's normal.
struct UserTouch {
  std::int64_t step = 0;                  //!< as Proprioception::tick
  ContactPart part = ContactPart::kArm;   //!< the robot's: a finger, or a link or the head
  double robot_speed = 0.0;  //!< m/s, the fastest the robot's part moved toward the hand
  double hand_speed = 0.0;   //!< m/s, the fastest the hand moved toward the robot
};

//! The arm's parts a person's hand can push.
enum class ArmPart : std::uint8_t { kLink0, kLink1, kLink2, kLink3, kLink4, kLink5, kLink6, kHead };

class Plant {
 public:
  explicit Plant(const PlantConfig& config);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  PlantObjectIndex AddObject(const PlantObjectSpec& spec);

  //! Applies `command` (clipped to the actuators' limits) for one fixed 5 ms step.
  void Step(const ActuatorCommand& command);

  //! The sensors after the latest step (before any: the initial pose, zero torques).
  const Proprioception& sensors() const;

  //! A person's hand: a force in W at a point of the part, applied during the next step only.
  void Push(ArmPart part, const Eigen::Vector3d& force_W, const Eigen::Vector3d& point_W);

  const PlantConfig& config() const;

  //! The person across the table: queue hand motions and seat moves; each Step runs them.
  UserScript& user();
  const UserScript& user() const;

 private:
  friend class PlantTruth;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ObjectTruth {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
  Eigen::Vector3d velocity;
};

//! The true state, which the robot cannot know. The mental model's side never uses this.
class PlantTruth {
 public:
  explicit PlantTruth(const Plant& plant) : plant_(plant) {}

  int object_count() const;
  const PlantObjectSpec& object_spec(PlantObjectIndex index) const;
  ObjectTruth object(PlantObjectIndex index) const;
  JointVector joint_angles() const;  //!< noiseless
  JointVector joint_rates() const;
  Eigen::Isometry3d head_pose() const;  //!< X_WH of the head body
  Eigen::Isometry3d camera_pose() const;  //!< X_WC: the head camera where it really is
  Eigen::Vector3d grasp_point() const;  //!< midway between the fingers, in W
  double gripper_opening() const;      //!< noiseless
  //! Each finger's total contact force on objects in the latest step.
  std::array<double, 2> finger_forces() const;
  //! Every spell of an object touched by the robot or the user's hand so far, in order of its
  //! first step (then key order); a spell still touching at the latest step ends there. One
  //! entry per unbroken spell, so holding an object costs nothing more per step.
  const std::vector<PlantContact>& contacts() const;
  //! Every step so far in which the robot touched the user's hand, once per robot part, in order.
  const std::vector<UserTouch>& user_touches() const;
  Eigen::Vector3d user_head() const;  //!< the centre of the user's head, in W
  //! X_W(hand): origin at the palm's centre, +x the direction the hand pulls, +z up.
  Eigen::Isometry3d user_hand() const;
  Eigen::Vector3d user_hand_velocity() const;

 private:
  const Plant& plant_;
};

}  // namespace simrip
