// SimRip — test helpers: a plant with Ripley in a ready pose, and a loop running the
// controller (or a procedure) against it tick by tick.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/arm_controller.hpp"
#include "control/procedure.hpp"
#include "plant/plant.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"

namespace simrip::testing {

//! Gripper pointing down, 0.2 m over the table's near part.
inline JointVector ReadyPose() {
  const ArmModel arm = ArmModel::Ripley();
  return SolveReach(arm, {{-0.15, 0.0, 0.2}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()},
                    JointVector::Zero()).q;
}

inline PlantConfig ReadyConfig(std::uint64_t seed = 1) {
  PlantConfig config;
  config.initial_angles = ReadyPose();
  config.seed = seed;
  return config;
}

//! Runs `procedure` until it ends or `seconds` pass; returns its outcome (failed on timeout).
inline ProcedureOutcome RunProcedure(Plant& plant, Procedure& procedure, double seconds = 20.0) {
  const int ticks = static_cast<int>(seconds / kControlPeriodSeconds);
  for (int i = 0; i < ticks && !procedure.done(); ++i) plant.Step(procedure.Tick(plant.sensors()));
  if (procedure.done()) return *procedure.outcome();
  return {ProcedureStatus::kFailed, "timed out in " + procedure.phase(), 0.0, 0.0};
}

//! A red token resting on the table at `at`.
inline PlantObjectSpec Token(bool ball, double size, const Eigen::Vector2d& at) {
  return {ball ? "red ball" : "red block", ball ? PlantShape::kBall : PlantShape::kBlock, Eigen::Vector3d::Constant(size),
          0.1, {"red", {200, 30, 30}}, Eigen::Vector3d(at.x(), at.y(), size / 2.0)};
}

//! Every contact the robot made with objects other than `target`, as a description.
inline std::vector<std::string> StrikesBesides(const PlantTruth& truth, PlantObjectIndex target) {
  std::vector<std::string> strikes;
  for (const PlantContact& contact : truth.contacts()) {
    if (contact.object != target && contact.part != ContactPart::kHand) {
      strikes.push_back("object " + std::to_string(contact.object) + " by the " + std::string(ContactPartName(contact.part)) +
                        " at step " + std::to_string(contact.first_step));
    }
  }
  return strikes;
}

inline void RunController(Plant& plant, ArmController& controller, double seconds,
                          const std::function<void()>& each_tick = {}) {
  const int ticks = static_cast<int>(seconds / kControlPeriodSeconds);
  for (int i = 0; i < ticks; ++i) {
    plant.Step(controller.Tick(plant.sensors()));
    if (each_tick) each_tick();
  }
}

}  // namespace simrip::testing
