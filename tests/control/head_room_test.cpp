// SimRip — room for the head: its outline over the tops that rise to it, and the turn with most room.
#include "control/head_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace simrip {
namespace {

const ArmModel kArm = ArmModel::Ripley();

Standing Pile(double x, double y, double size, double top) { return {{{x, y}, {size, size}}, top}; }

//! The least distance from the head's outline (sampled on a fine grid of its rectangle) to a footprint.
double SampledGap(const Eigen::Vector2d& at, const Eigen::Vector2d& closing, const Footprint& other) {
  constexpr int kSteps = 100;
  const Eigen::Vector2d u = closing.normalized(), v(-u.y(), u.x());
  double least = 1e9;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const Eigen::Vector2d p = at + (i / double(kSteps) - 0.5) * kArm.head_size.y() * u +
                                (j / double(kSteps) - 0.5) * kArm.head_size.x() * v;
      least = std::min(least, ((p - other.centre).cwiseAbs() - other.size / 2.0).cwiseMax(0.0).norm());
    }
  }
  return least;
}

TEST(HeadRoomTest, TopsBelowTheHeadsBottomLeaveItAllTheRoom) {
  const Standing low = Pile(0.0, 0.05, 0.05, 0.06);
  const std::array<Standing, 1> around{low};
  EXPECT_EQ(HeadGap(kArm, {0, 0}, {1, 0}, 0.06 + kHeadSlack + 0.001, around), std::numeric_limits<double>::infinity());
  EXPECT_LT(HeadGap(kArm, {0, 0}, {1, 0}, 0.06 + kHeadSlack - 0.001, around), 0.0);
}

TEST(HeadRoomTest, TheHeadIsWiderAlongTheClosingAxisThanAcrossIt) {
  // A pile's face 6 cm from the grasp point along y: the head, 14 cm along the closing axis
  // and 10 cm across, overlaps it closing along y and clears it by 1 cm closing along x.
  const std::array<Standing, 1> around{Pile(0.0, 0.06 + 0.025, 0.05, 0.11)};
  EXPECT_NEAR(HeadGap(kArm, {0, 0}, {0, 1}, 0.09, around), 0.06 - kArm.head_size.y() / 2.0, 1e-12);
  EXPECT_NEAR(HeadGap(kArm, {0, 0}, {1, 0}, 0.09, around), 0.06 - kArm.head_size.x() / 2.0, 1e-12);
  const auto turn = RoomiestHeadTurn(kArm, {0, 0}, 0.09, around, [](const Eigen::Vector2d&) { return true; });
  ASSERT_TRUE(turn);
  EXPECT_NEAR(std::abs(turn->x()), 1.0, 1e-9) << "closes along x";
}

TEST(HeadRoomTest, TheGapNeverExceedsTheTrueDistanceAndMatchesItAlongAnAxis) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> place(-0.2, 0.2), size(0.03, 0.06), angle(0.0, std::numbers::pi);
  for (int trial = 0; trial < 200; ++trial) {
    const Standing other = Pile(place(random), place(random), size(random), 0.12);
    const Eigen::Vector2d closing(std::cos(angle(random)), std::sin(angle(random)));
    const double gap = HeadGap(kArm, {0, 0}, closing, 0.09, std::array<Standing, 1>{other});
    const double sampled = SampledGap({0, 0}, closing, other.footprint);
    if (gap > 0.0) {
      EXPECT_LE(gap, sampled + 0.001) << "trial " << trial;
    }
    if (sampled == 0.0) {
      EXPECT_LE(gap, 0.0) << "trial " << trial << ": they overlap";
    }
  }
}

TEST(HeadRoomTest, ATurnTheArmCannotTakeIsNeverChosen) {
  const std::array<Standing, 1> around{Pile(0.0, 0.085, 0.05, 0.11)};
  const auto along_y = [](const Eigen::Vector2d& closing) { return std::abs(closing.y()) > 0.999; };
  const auto turn = RoomiestHeadTurn(kArm, {0, 0}, 0.09, around, along_y);
  ASSERT_TRUE(turn);
  EXPECT_NEAR(std::abs(turn->y()), 1.0, 1e-9);
  EXPECT_FALSE(RoomiestHeadTurn(kArm, {0, 0}, 0.09, around, [](const Eigen::Vector2d&) { return false; }));
}

TEST(HeadRoomTest, TheHandsRoomIsMeasuredFromItsFingertipsAndItsHeadAlike) {
  const Eigen::Vector3d down(0, 0, -1), along_y(0, 1, 0);
  // The closed fingertips 1 cm over a 2 cm cube under them.
  const HandPose over_a_cube{{0.0, 0.0, 0.03}, down, along_y};
  EXPECT_NEAR(HandRoom(kArm, over_a_cube, std::array<Standing, 1>{Pile(0.0, 0.0, 0.02, 0.02)}), 0.01, 1e-9);
  // The head, 14 cm along the closing axis, a finger's length (6 cm) over the fingertips: a
  // pile 10 cm tall whose face is 6 cm off along y reaches 1 cm into it; 6 cm off along x, it
  // is 1 cm clear of the head's side.
  EXPECT_NEAR(HandRoom(kArm, over_a_cube, std::array<Standing, 1>{Pile(0.0, 0.085, 0.05, 0.10)}), -0.01, 1e-9);
  EXPECT_NEAR(HandRoom(kArm, over_a_cube, std::array<Standing, 1>{Pile(0.085, 0.0, 0.05, 0.10)}), 0.01, 1e-9);
  // Leant 26 degrees toward the pile, the head swings away from it and clears it.
  const Eigen::Vector3d toward_y(0.0, std::sin(0.45), -std::cos(0.45));
  const HandPose leant{{0.0, 0.0, 0.03}, toward_y, {1, 0, 0}};
  EXPECT_GT(HandRoom(kArm, leant, std::array<Standing, 1>{Pile(0.0, 0.085, 0.05, 0.10)}), 0.005);
}

}  // namespace
}  // namespace simrip
