#include "soak/plant_trial.hpp"

#include "robot/arm_model.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {
namespace {

//! s a procedure may take before the trial calls it failed.
constexpr double kProcedureLimit = 20.0;

}  // namespace

PlantConfig TrialPlantConfig(std::uint64_t seed) {
  PlantConfig config;
  const ArmModel arm = ArmModel::Ripley();
  config.initial_angles =
      SolveReach(arm, {{-0.15, 0.0, 0.2}, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitY()}, JointVector::Zero()).q;
  config.seed = seed;
  return config;
}

std::string RunToEnd(Plant& plant, Procedure& procedure, const std::function<void()>& each_step) {
  const int ticks = static_cast<int>(kProcedureLimit / kControlPeriodSeconds);
  for (int i = 0; i < ticks && !procedure.done(); ++i) {
    plant.Step(procedure.Tick(plant.sensors()));
    if (each_step) each_step();
  }
  if (!procedure.done()) return "timed out in " + procedure.phase();
  return procedure.outcome()->ok() ? std::string() : procedure.outcome()->reason;
}

}  // namespace simrip
