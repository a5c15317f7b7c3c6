// SimRip — tests of the reach judge: the arm's reach from above over the table, by the search
// the judge makes, against points plainly within and beyond it.
#include "evaluation/reach.hpp"

#include <random>

#include <gtest/gtest.h>

namespace simrip {
namespace {

const Eigen::Vector3d kToken = Eigen::Vector3d::Constant(0.045);

TEST(ReachTest, TokensInTheMiddleOfTheReachAreReachableAndOnesBeyondOrUnderTheArmAreNot) {
  const ArmModel arm = ArmModel::Ripley();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> x(-0.24, -0.04), y(-0.15, 0.15);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d centre(x(rng), y(rng), 0.0225);
    EXPECT_TRUE(ReachableFromAbove(arm, centre, kToken, ReachAct::kTouch)) << centre.transpose();
    EXPECT_TRUE(ReachableFromAbove(arm, centre, kToken, ReachAct::kTopGrasp)) << centre.transpose();
  }
  // Upper arm and forearm span 0.92 m at most, and from above the hand hangs 0.18 m under the
  // wrist: a token 1.0 m from the post cannot be had from above; nor one 5 cm in front of it,
  // where the elbow would have to fold past its limit.
  for (const Eigen::Vector3d& far : {Eigen::Vector3d(0.45, 0.45, 0.0225), Eigen::Vector3d(-0.55, 1.0, 0.0225),
                                     Eigen::Vector3d(-0.50, 0.0, 0.0225)}) {
    EXPECT_FALSE(ReachableFromAbove(arm, far, kToken, ReachAct::kTouch)) << far.transpose();
    EXPECT_FALSE(ReachableFromAbove(arm, far, kToken, ReachAct::kTopGrasp)) << far.transpose();
  }
}

}  // namespace
}  // namespace simrip
