// SimRip — the changing state of the mental model (MuJoCo's mjData). A snapshot is this,
// encoded; restoring it into a fresh world reproduces the original run bit for bit.
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "world/tick_input.hpp"
#include "world/types.hpp"

namespace simrip {

//! A rigid body's dynamic state exactly as ODE holds it (q and R both, as ODE keeps both).
struct BodyState {
  Vec3 position{};
  std::array<double, 4> quaternion{1.0, 0.0, 0.0, 0.0};
  std::array<double, 12> rotation{};  //!< ODE's 3x4 row-major matrix, padding included
  Vec3 linear_velocity{};
  Vec3 angular_velocity{};
  bool operator==(const BodyState&) const = default;
};

struct ObjectState {
  ObjectId id = 0;
  ObjectProperties properties;
  ObjectStatus status = ObjectStatus::kVisible;
  Tick first_seen = 0;
  Tick last_seen = 0;
  bool moving = false;  //!< hysteresis state behind started_moving/stopped_moving
  bool carried = false;  //!< the user's hand has moved it since it last rested (moved_by_user said)
  bool asleep = false;  //!< left out of the solver until touched or observed
  std::int32_t rest_ticks = 0;  //!< consecutive ticks below the sleep thresholds
  BodyState body;       //!< frozen at removal for gone objects
  std::optional<double> weight;  //!< kg, as the robot last weighed it; unknown until then
  bool operator==(const ObjectState&) const = default;
};

struct WorldState {
  Tick tick = 0;
  unsigned long rng_seed = 0;  //!< ODE's global generator, which dWorldQuickStep consumes
  ObjectId next_id = 1;
  std::vector<ObjectState> objects;  //!< creation order, gone ones included
  std::optional<RobotReading> robot;  //!< the held proprioception; poses the self-image
  std::optional<Vec3> user_head;
  std::optional<Vec3> user_head_at_last_move;  //!< anchor of the user_moved hysteresis
  std::optional<ObjectId> held;  //!< what the gripper holds, as its grasp and release acts said
  std::vector<std::pair<ObjectId, ObjectId>> contacts;  //!< object pairs touching, sorted
  bool operator==(const WorldState&) const = default;

  const ObjectState* Find(ObjectId id) const;
};

}  // namespace simrip
