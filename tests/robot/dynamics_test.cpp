// SimRip — tests of gravity torques and the mass matrix.
#include "robot/dynamics.hpp"

#include <random>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"

namespace simrip {
namespace {

//! Potential energy, summed body by body independently of dynamics.cpp's Jacobians.
double PotentialEnergy(const ArmModel& arm, const JointVector& q) {
  const ArmFrames f = ForwardKinematics(arm, q);
  double energy = 0.0;
  for (int i = 0; i < kArmJoints; ++i) energy += arm.links[i].mass * arm.gravity * f.link_centre_W[i].z();
  energy += arm.head_mass * arm.gravity * f.X_WH.translation().z();
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d finger(0.0, side * arm.FingerCentreSpacing(arm.gripper.max_opening) / 2.0,
                                 arm.GraspOffset());
    energy += arm.gripper.finger_mass * arm.gravity * (f.X_WH * finger).z();
  }
  return energy;
}

TEST(DynamicsTest, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = u(rng);
    const JointVector tau = GravityTorques(arm, q);
    for (int j = 0; j < kArmJoints; ++j) {
      const double h = 1e-6;
      JointVector up = q, down = q;
      up[j] += h;
      down[j] -= h;
      EXPECT_NEAR(tau[j], (PotentialEnergy(arm, up) - PotentialEnergy(arm, down)) / (2 * h), 1e-6);
    }
  }
}

TEST(DynamicsTest, PayloadAddsItsUnitLoadTorques) {
  const ArmModel arm = ArmModel::Ripley();
  JointVector q;
  q << 0.3, 1.0, -0.2, 0.9, 0.1, 0.8, 0.0;
  const JointVector diff = GravityTorques(arm, q, {0.25}) - GravityTorques(arm, q);
  EXPECT_LT((diff - 0.25 * UnitLoadTorques(arm, q)).norm(), 1e-12);
  EXPECT_GT(std::abs(diff[1]), 0.25 * arm.gravity * 0.3);  // a lever of well over 0.3 m at the shoulder
  // Hung 2 cm further out along the approach, the same load turns the wrist's pitch harder.
  const JointVector beyond = GravityTorques(arm, q, {0.25, 0.02}) - GravityTorques(arm, q);
  EXPECT_LT((beyond - 0.25 * UnitLoadTorques(arm, q, 0.02)).norm(), 1e-12);
  EXPECT_GT((beyond - diff).norm(), 1e-3);
}

TEST(DynamicsTest, APayloadAddsItsPointMassesKineticEnergy) {
  const ArmModel arm = ArmModel::Ripley();
  JointVector q, rates;
  q << -0.2, 0.7, 0.3, 1.1, -0.1, 0.6, 0.4;
  rates << 0.3, -0.2, 0.5, 0.1, -0.4, 0.2, 0.6;
  const Payload load{0.4, 0.015};
  const double added = 0.5 * rates.dot((MassMatrix(arm, q, load) - MassMatrix(arm, q)) * rates);
  // The load point's velocity, by finite differences of where it is.
  const double h = 1e-7;
  const auto where = [&](const JointVector& x) {
    const ArmFrames f = ForwardKinematics(arm, x);
    return Eigen::Vector3d(f.grasp_W + load.beyond_grasp * f.approach());
  };
  const Eigen::Vector3d velocity = (where(q + h * rates) - where(q)) / h;
  EXPECT_NEAR(added, 0.5 * load.kg * velocity.squaredNorm(), 1e-6);
}

TEST(DynamicsTest, MassMatrixIsSymmetricPositiveDefiniteAndMatchesTheStraightArm) {
  const ArmModel arm = ArmModel::Ripley();
  const auto M = MassMatrix(arm, JointVector::Zero());
  EXPECT_LT((M - M.transpose()).norm(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kArmJoints, kArmJoints>> eigen(M);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  // Upright, the shoulder pitch swings everything above it: Σ m r² + own inertias.
  const ArmFrames f = ForwardKinematics(arm, JointVector::Zero());
  const double shoulder = f.X_WL[1].translation().z();
  double lower_bound = 0.0;
  for (int i = 1; i < kArmJoints; ++i) {
    lower_bound += arm.links[i].mass * std::pow(f.link_centre_W[i].z() - shoulder, 2);
  }
  lower_bound += arm.head_mass * std::pow(f.X_WH.translation().z() - shoulder, 2);
  EXPECT_GT(M(1, 1), lower_bound);
  EXPECT_LT(M(1, 1), lower_bound * 1.2);
}

}  // namespace
}  // namespace simrip
