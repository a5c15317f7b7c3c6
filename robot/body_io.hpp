// SimRip — what crosses between Ripley's body and its controller each 5 ms: the actuator
// command going in and the proprioception coming out. The plant (simulated or real) and
// control/ both speak this; neither needs the other.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>

#include "robot/arm_model.hpp"

namespace simrip {

inline constexpr std::chrono::microseconds kControlPeriod{5000};  //!< forces computed every 5 ms
inline constexpr double kControlPeriodSeconds = 0.005;

struct ActuatorCommand {
  JointVector torque = JointVector::Zero();  //!< N·m about each joint's axis; clipped by the body
  double gripper_force = 0.0;                //!< N per finger: + closes, − opens
  //! m: opening (gripper_force < 0), the fingers stop at this gap between their inner faces (a
  //! servo with |gripper_force| at most), closing in to it from wider; beyond the widest, fully.
  double gripper_open_to = std::numeric_limits<double>::infinity();
};

//! One sample of the body's sensors.
struct Proprioception {
  std::int64_t tick = 0;                      //!< control periods since the body started
  JointVector joint_angles = JointVector::Zero();   //!< radians, with sensor noise
  JointVector joint_torques = JointVector::Zero();  //!< N·m the series-elastic actuators exert
  double gripper_opening = 0.0;               //!< metres between the fingers' inner faces
  double gripper_pressure = 0.0;              //!< N, the weaker finger's contact force on an object
  bool operator==(const Proprioception&) const = default;
};

}  // namespace simrip
