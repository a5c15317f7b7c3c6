// SimRip — what sensing and control hand the mental model each tick.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "world/types.hpp"

namespace simrip {

inline constexpr int kJointCount = 7;

//! Proprioception. Stored as float, as a sensor reports it, so the logged input is exact.
struct RobotReading {
  std::array<float, kJointCount> joints{};  //!< radians
  std::array<float, kJointCount> forces{};  //!< newton-metres, as sensed
  float gripper = 0.0f;                     //!< 0 open .. 1 closed
  bool operator==(const RobotReading&) const = default;
};

enum class ObservationKind : std::uint8_t {
  kAppear = 0,  //!< a new object: properties, position, velocity; the world assigns the next id
  kUpdate = 1,  //!< a tracked object seen: corrects its position and/or velocity
  kUnseen = 2,  //!< a tracked object not seen this frame: `unseen_status` says why; a position
                //!< or velocity given is inferred (the user's hand carries it while hiding it)
  kRemove = 3,  //!< the object is judged gone (a "magical disappearance")
};

struct Observation {
  ObservationKind kind = ObservationKind::kUpdate;
  ObjectId object = 0;  //!< the object concerned; unused for kAppear
  ObjectProperties properties;  //!< kAppear only
  std::optional<Vec3> position;  //!< kAppear (required), kUpdate (if measured), kUnseen (if inferred)
  std::optional<Vec3> velocity;  //!< kAppear (absent: at rest), kUpdate, kUnseen (likewise)
  ObjectStatus unseen_status = ObjectStatus::kOutOfView;  //!< kUnseen: out_of_view or occluded
  bool by_hand = false;  //!< kUpdate, kUnseen: the position or velocity is the user's hand carrying it
  bool operator==(const Observation&) const = default;
};

//! What the robot did to an object, as its own procedures report it when they finish: the
//! robot knows it touched or weighed something from proprioception, not from vision.
enum class RobotActKind : std::uint8_t { kTouched = 0, kGrasped = 1, kReleased = 2, kWeighed = 3 };

struct RobotAct {
  RobotActKind kind = RobotActKind::kTouched;
  ObjectId object = 0;
  double value = 0.0;  //!< kWeighed: the load the procedure measured, kg; else 0
  bool operator==(const RobotAct&) const = default;
};

//! Everything that drives one step. Absent parts mean "no new reading": the world holds the last.
struct TickInput {
  std::optional<RobotReading> robot;
  std::optional<Vec3> user_head;
  std::vector<Observation> observations;
  std::vector<RobotAct> acts;  //!< procedures that finished during this tick
  bool operator==(const TickInput&) const = default;
};

}  // namespace simrip
