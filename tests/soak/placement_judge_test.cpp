// SimRip — the placement judge on made-up settled truths: each rule passes what it should and
// fails, saying why, what it should not.
#include "soak/placement_judge.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace simrip {
namespace {

const TrueObject kBlock{0, "block", "block", {0.04, 0.04, 0.04}, "red", 0.1};
const TrueObject kBall{1, "ball", "ball", {0.04, 0.04, 0.04}, "blue", 0.1};

TruePose At(double x, double y, double z = 0.02, double yaw = 0.0) {
  return {{x, y, z}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

//! The held block (index 0) against a reference block (1) at the origin; the robot views from -x.
PlacementVerdict Judge(Placement placement, const TruePose& held, const Eigen::Vector2d& was = {0.0, -0.14},
                       const TruePose& second = At(0.0, 0.2)) {
  const std::vector<TrueObject> objects = {kBlock, kBlock, kBlock};
  const std::vector<TruePose> settled = {held, At(0.0, 0.0), second};
  return JudgePlacement({placement, 0, 1, 2, was, {-0.55, 0.0}}, objects, settled);
}

TEST(PlacementJudgeTest, TrueGapIsBetweenTurnedOutlinesAndZeroWhenTheyOverlap) {
  EXPECT_NEAR(TrueGap(kBlock, At(0.06, 0.0), kBlock, At(0.0, 0.0)), 0.02, 1e-3);
  EXPECT_NEAR(TrueGap(kBall, At(0.06, 0.0), kBlock, At(0.0, 0.0)), 0.02, 1e-3);
  // Turned 45 degrees, a 4 cm block reaches 2.83 cm from its centre.
  EXPECT_NEAR(TrueGap(kBlock, At(0.07, 0.0, 0.02, std::numbers::pi / 4), kBlock, At(0.0, 0.0)), 0.07 - 0.02 - 0.0283, 1e-3);
  EXPECT_EQ(TrueGap(kBlock, At(0.01, 0.0), kBlock, At(0.0, 0.0)), 0.0);
  // Tipped onto a side (a quarter turn about x), a cube lies on the same square.
  TruePose tipped = At(0.06, 0.03);
  tipped.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(TrueGap(kBlock, tipped, kBlock, At(0.0, 0.0)), 0.02, 1e-3);
  const TrueObject brick{2, "brick", "block", {0.08, 0.04, 0.02}, "red", 0.1};
  TruePose brick_tipped = tipped;
  brick_tipped.position = {0.08, 0.0, 0.02};
  EXPECT_NEAR(TrueGap(brick, brick_tipped, kBlock, At(0.0, 0.0)), 0.02, 1e-3) << "lying on its 8 x 2 side, 4 cm from its centre";
  brick_tipped.position = {0.0, 0.04, 0.02};
  EXPECT_NEAR(TrueGap(brick, brick_tipped, kBlock, At(0.0, 0.0)), 0.01, 1e-3) << "1 cm across its 2 cm width";
}

TEST(PlacementJudgeTest, BesideWantsOneToThreeCentimetresOnTheSideMeant) {
  // The robot looks along +x at the origin: its left is +y.
  EXPECT_TRUE(Judge(Placement::kLeftOf, At(0.0, 0.06)).right);
  EXPECT_NEAR(Judge(Placement::kLeftOf, At(0.0, 0.065)).error, 0.005, 1e-3);
  EXPECT_EQ(Judge(Placement::kLeftOf, At(0.0, 0.08)).why, "the outlines are 4.0 cm apart, not 1 to 3 cm");
  EXPECT_EQ(Judge(Placement::kLeftOf, At(0.0, 0.045)).why, "the outlines are 0.5 cm apart, not 1 to 3 cm");
  EXPECT_EQ(Judge(Placement::kRightOf, At(0.0, 0.06)).why, "it is not right of it");
  EXPECT_TRUE(Judge(Placement::kBehind, At(0.06, 0.0)).right);
  EXPECT_TRUE(Judge(Placement::kInFrontOf, At(-0.06, 0.0)).right);
  EXPECT_EQ(Judge(Placement::kInFrontOf, At(0.0, -0.06)).why, "it is not in front of it");
  EXPECT_TRUE(Judge(Placement::kNextTo, At(0.0, -0.06)).right) << "toward where it was, at -y";
  EXPECT_TRUE(Judge(Placement::kNextTo, At(0.0, 0.06)).right) << "any side: where it was may have had no room";
  EXPECT_EQ(Judge(Placement::kNextTo, At(0.0, 0.09)).why, "the outlines are 5.0 cm apart, not 1 to 3 cm");
  EXPECT_EQ(Judge(Placement::kLeftOf, At(0.0, 0.06, 0.05)).why, "not resting on the table");
}

TEST(PlacementJudgeTest, OnBetweenAwayAndTheOtherSideKeepTheirOwnRules) {
  EXPECT_TRUE(Judge(Placement::kOn, At(0.005, 0.0, 0.06)).right);
  EXPECT_EQ(Judge(Placement::kOn, At(0.015, 0.0, 0.06)).why, "1.5 cm off the other's centre");
  EXPECT_EQ(Judge(Placement::kOn, At(0.0, 0.0, 0.02)).why, "not resting on the other's top");
  EXPECT_TRUE(Judge(Placement::kBetween, At(0.005, 0.1)).right);
  EXPECT_EQ(Judge(Placement::kBetween, At(0.0, 0.12)).why, "2.0 cm off the midpoint");
  EXPECT_TRUE(Judge(Placement::kAwayFrom, At(0.0, -0.3)).right) << "0.30 from it, it was 0.14";
  EXPECT_EQ(Judge(Placement::kAwayFrom, At(0.0, -0.25)).why, "only 11.0 cm further away");
  EXPECT_NEAR(Judge(Placement::kAwayFrom, At(0.0, -0.25)).error, 0.04, 1e-9);
  // It was 14 cm to the robot's right: the other side is 14 cm to its left.
  EXPECT_TRUE(Judge(Placement::kOtherSideOf, At(0.005, 0.14)).right);
  EXPECT_EQ(Judge(Placement::kOtherSideOf, At(0.0, -0.1)).why, "it stayed on the same side");
  EXPECT_EQ(Judge(Placement::kOtherSideOf, At(0.0, 0.2)).why, "6.0 cm off the mirror image");
}

}  // namespace
}  // namespace simrip
