// SimRip tests — the raw bytes of a scenario's sensors, to compare two runs bit for bit.
#pragma once

#include <vector>

#include "plant/scenarios/tabletop_scenario.hpp"

namespace simrip::testing {

//! The sensors after the scenario's latest step, field by field (the struct's padding is not
//! part of the stream), appended to `bytes`.
inline void AppendSensorBytes(const TabletopScenario& scenario, std::vector<unsigned char>& bytes) {
  const auto append = [&bytes](const void* data, std::size_t size) {
    const auto* b = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), b, b + size);
  };
  const Proprioception& p = scenario.sensors();
  append(&p.tick, sizeof p.tick);
  append(p.joint_angles.data(), sizeof(double) * kArmJoints);
  append(p.joint_torques.data(), sizeof(double) * kArmJoints);
  append(&p.gripper_opening, sizeof p.gripper_opening);
  append(&p.gripper_pressure, sizeof p.gripper_pressure);
}

}  // namespace simrip::testing
