// SimRip — one grasp trial: the token, the grasp and lift, the carry and put, the truth's verdict.
#include "soak/grasp_trials.hpp"

#include <random>

#include "control/arm_controller.hpp"
#include "control/procedures.hpp"
#include "robot/arm_model.hpp"
#include "soak/plant_trial.hpp"

namespace simrip {
namespace {

//! m the token is carried, at least.
constexpr double kLeastCarry = 0.15;
//! m the lift raises it.
constexpr double kLift = 0.1;
//! m from the grasp point beyond which a token has left the fingers.
constexpr double kOutOfHand = 0.03;
//! s the plant runs after the put, the arm held, for the token to settle.
constexpr double kSettle = 1.0;

}  // namespace

GraspTrial RunGraspTrial(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const auto uniform = [&random](double low, double high) { return std::uniform_real_distribution<double>(low, high)(random); };
  const auto anywhere = [&] {
    return Eigen::Vector2d(uniform(kWorkspaceXMin, kWorkspaceXMax), uniform(-kWorkspaceHalfY, kWorkspaceHalfY));
  };
  GraspTrial trial;
  trial.ball = uniform(0, 1) < 0.5;
  trial.size = uniform(0.03, 0.06);
  trial.mass = uniform(0.02, 0.5);
  trial.at = anywhere();
  do {
    trial.to = anywhere();
  } while ((trial.to - trial.at).norm() < kLeastCarry);

  Plant plant(TrialPlantConfig(seed));
  const PlantObjectSpec spec{trial.ball ? "green ball" : "green block", trial.ball ? PlantShape::kBall : PlantShape::kBlock,
                             Eigen::Vector3d::Constant(trial.size), trial.mass, {"green", {30, 200, 30}},
                             Eigen::Vector3d(trial.at.x(), trial.at.y(), trial.size / 2.0)};
  const PlantObjectIndex token = plant.AddObject(spec);
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const PlantTruth truth(plant);
  const Eigen::Vector3d believed = spec.position + Eigen::Vector3d(uniform(-0.002, 0.002), uniform(-0.002, 0.002), 0.0);

  if (std::string why = RunToEnd(plant, *skills.Grasp(believed, spec.size)); !why.empty()) {
    trial.failed = "grasp: " + why;
    return trial;
  }
  if (std::string why = RunToEnd(plant, *skills.Lift(kLift)); !why.empty()) {
    trial.failed = "lift: " + why;
    return trial;
  }
  const Eigen::Vector3d lifted = truth.object(token).position;
  trial.held = lifted.z() > trial.size / 2.0 + kLift / 2.0 && (lifted - truth.grasp_point()).norm() < kOutOfHand;
  auto put = skills.Put({trial.to.x(), trial.to.y(), trial.size / 2.0});
  const auto watch = [&] {
    const std::string phase = put->done() ? "" : put->phase();  // until "open", the fingers hold it
    const bool in_hand = phase == "rise" || phase == "carry" || phase == "lower";
    if (in_hand && (truth.object(token).position - truth.grasp_point()).norm() > kOutOfHand) trial.dropped = true;
  };
  if (std::string why = RunToEnd(plant, *put, watch); !why.empty()) trial.failed = "put: " + why;
  const int settle = static_cast<int>(kSettle / kControlPeriodSeconds);
  for (int i = 0; i < settle; ++i) plant.Step(controller.Tick(plant.sensors()));
  trial.landed_off = (truth.object(token).position.head<2>() - trial.to).norm();
  return trial;
}

}  // namespace simrip
