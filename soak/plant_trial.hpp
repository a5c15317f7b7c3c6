// SimRip — what the plant-only trials share (placements, grasps): Ripley ready over the near
// half of the table, and a procedure run to its end against the plant, step by step.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "control/procedure.hpp"
#include "plant/plant.hpp"

namespace simrip {

//! A plant with no objects yet, the arm ready 0.2 m over (-0.15, 0) with its gripper down.
PlantConfig TrialPlantConfig(std::uint64_t seed);

//! Runs `procedure` until it ends, at most 20 s; its reason when it failed or ran out of time,
//! else "". `each_step`, if given, sees the plant after every step.
std::string RunToEnd(Plant& plant, Procedure& procedure, const std::function<void()>& each_step = {});

}  // namespace simrip
