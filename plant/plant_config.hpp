// SimRip — the description of a ground-truth tabletop: table, surface, sensor noise, objects.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/drawing.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

enum class PlantShape : std::uint8_t { kBall, kBlock };

struct TrueColour {
  std::string name;                //!< e.g. "blue"
  std::array<std::uint8_t, 3> rgb{};
  bool operator==(const TrueColour&) const = default;
};

//! A passive object as it really is.
struct PlantObjectSpec {
  std::string name;                //!< for people reading tests; not an id the robot knows
  PlantShape shape = PlantShape::kBlock;
  Eigen::Vector3d size{0.05, 0.05, 0.05};  //!< blocks: full edge lengths; balls: size.x() is the diameter
  double mass = 0.1;               //!< kg
  TrueColour colour;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          //!< centre, in W
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  //!< of the centre at the start, m/s in W
};

//! The person across the table: a head on a seat that slides along the far side, and one
//! hand (a palm with fingers hanging from its back edge, so it can hook and pull a ball).
struct UserSpec {
  double head_radius = 0.1;
  double head_x = 0.75;      //!< the far side's seats lie on this line, past the table's edge
  double head_z = 0.35;
  double seat_y = 0.0;       //!< where the user sits at the start
  Eigen::Vector3d palm_size{0.09, 0.08, 0.02};     //!< hand frame: +x the pulling direction
  Eigen::Vector3d fingers_size{0.02, 0.08, 0.06};  //!< hang from the palm's −x edge, tops flush
  double hand_mass = 0.4;    //!< kg
  Eigen::Vector3d hand_rest{0.55, 0.2, 0.2};  //!< where the hand waits at the start, in W
  double hand_yaw = 0.0;     //!< rad about W's z; 0: the hand's +x along W's +x (toward the user)
  double hand_bandwidth = 30.0;  //!< rad/s of the hand's position servo
  double hand_max_force = 30.0;  //!< N: the arm behind the hand is strong, not infinitely so
};

//! The room's light when a scene sets none: above the table, a little toward the user's left
//! and the robot's far side, casting hard shadows.
inline render::Light RoomLight() { return render::Light{Eigen::Vector3d(0.3, 0.4, 1.0), 0.35, true}; }

//! The room's light from `at` seconds into the episode on: a lamp switched, a cloud passing.
struct LightChange {
  double at = 0.0;
  render::Light light;
  bool operator==(const LightChange&) const = default;
};

//! How the head camera's automatic exposure and white balance wander: each a slow sine about 1,
//! scaling a frame's channels by up to ± these shares. Zero: a camera with both fixed.
struct CameraDrift {
  double exposure = 0.0;       //!< all three channels alike
  double white_balance = 0.0;  //!< each channel on its own
  double period = 20.0;        //!< s, of the exposure's sine; the white balance's are 1.6 times slower
  bool operator==(const CameraDrift&) const = default;
};

struct PlantConfig {
  ArmModel arm = ArmModel::Ripley();
  JointVector initial_angles = JointVector::Zero();
  Eigen::Vector3d table_size{0.9, 1.2, 0.05};  //!< as world/world_model.hpp; top at z = 0
  double floor_z = -0.75;

  double friction = 0.6;          //!< objects, table, links
  double finger_friction = 1.0;   //!< rubber finger pads
  double rolling_friction = 0.001;  //!< balls roll to a stop
  UserSpec user;
  double soft_erp = 0.2;
  double soft_cfm = 1e-5;
  render::Light light = RoomLight();
  std::vector<LightChange> light_changes;  //!< in time order
  CameraDrift camera_drift;

  // Sensor noise: Gaussian, from a seeded generator, so a seed fixes the whole run.
  std::uint64_t seed = 1;
  double joint_angle_noise = 2e-4;   //!< rad, one standard deviation (a 15-bit encoder's scale)
  double joint_torque_noise = 0.02;  //!< N·m
  double gripper_noise = 2e-4;       //!< m
};

//! The light in effect `seconds` into the episode: the last change due by then, or the first.
inline const render::Light& LightAt(const PlantConfig& config, double seconds) {
  const render::Light* light = &config.light;
  for (const LightChange& change : config.light_changes) {
    if (change.at <= seconds) light = &change.light;
  }
  return *light;
}

}  // namespace simrip
