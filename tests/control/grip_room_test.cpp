// SimRip — room for the fingers: footprint gaps, the grasp's axis and opening, the spot beside.
#include "control/grip_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace simrip {
namespace {

const GripperSpec kGripper = ArmModel::Ripley().gripper;

Footprint Square(double x, double y, double size) { return {{x, y}, {size, size}}; }

//! The least distance from a point of a (sampled on a fine grid) to b: 0 when they overlap.
double SampledGap(const Footprint& a, const Footprint& b) {
  constexpr int kSteps = 120;
  double least = 1e9;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const Eigen::Vector2d p = a.centre + a.size.cwiseProduct(Eigen::Vector2d(i, j) / kSteps - Eigen::Vector2d(0.5, 0.5));
      least = std::min(least, ((p - b.centre).cwiseAbs() - b.size / 2.0).cwiseMax(0.0).norm());
    }
  }
  return least;
}

TEST(GripRoomTest, GapIsTheDistanceBetweenOutlinesAndNegativeWhenTheyOverlap) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> place(-0.15, 0.15), size(0.02, 0.08);
  for (int trial = 0; trial < 200; ++trial) {
    const Footprint a{{place(random), place(random)}, {size(random), size(random)}};
    const Footprint b{{place(random), place(random)}, {size(random), size(random)}};
    const double gap = Gap(a, b);
    EXPECT_DOUBLE_EQ(gap, Gap(b, a));
    if (gap > 0.0) {
      EXPECT_NEAR(gap, SampledGap(a, b), 0.0005) << "trial " << trial;
    } else {
      EXPECT_NEAR(SampledGap(a, b), 0.0, 1e-12) << "trial " << trial << ": they share points";
    }
  }
  EXPECT_NEAR(Gap(Square(0, 0, 0.04), Square(0.05, 0, 0.04)), 0.01, 1e-12);
  EXPECT_NEAR(Gap(Square(0, 0, 0.04), Square(0.03, 0.0, 0.04)), -0.01, 1e-12);
}

TEST(GripRoomTest, ALoneObjectIsGraspedAcrossYWithTheFingersWideOpen) {
  const std::optional<FingerSpread> spread = ChooseGrasp(kGripper, Square(-0.2, 0.1, 0.045), {});
  ASSERT_TRUE(spread.has_value());
  EXPECT_EQ(spread->axis, 1);
  EXPECT_NEAR(spread->opening, 0.045 + 2 * GripRoomOptions{}.margin, 1e-9);
}

TEST(GripRoomTest, NeighboursCloseAlongYTurnTheFingersToX) {
  // 1 cm from both y faces: fingers across y would land on them.
  const Footprint target = Square(-0.2, 0.1, 0.045);
  const std::vector<Footprint> rows = {Square(-0.2, 0.1 + 0.055, 0.045), Square(-0.2, 0.1 - 0.055, 0.045)};
  const std::optional<FingerSpread> spread = ChooseGrasp(kGripper, target, rows);
  ASSERT_TRUE(spread.has_value());
  EXPECT_EQ(spread->axis, 0);
  EXPECT_GE(RoomAround(kGripper, target, *spread, rows), GripRoomOptions{}.room - 1e-9);
  // Where the arm cannot turn its fingers to x, y it is, the best it can do.
  const auto only_y = [](int axis) { return axis == 1; };
  const std::optional<FingerSpread> turned_back = ChooseGrasp(kGripper, target, rows, {}, only_y);
  ASSERT_TRUE(turned_back.has_value());
  EXPECT_EQ(turned_back->axis, 1);
  EXPECT_NEAR(turned_back->opening, 0.045 + 2 * GripRoomOptions{}.min_margin, 1e-9) << "as narrow as it may";
}

TEST(GripRoomTest, NeighboursOnEverySideNarrowTheOpening) {
  // 2.8 cm from every face: wide open, a finger (1 cm thick) would come within 1 cm of one.
  const Footprint target = Square(0.0, 0.0, 0.04);
  std::vector<Footprint> around;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
    around.push_back({0.068 * d, {0.04, 0.04}});
  }
  const std::optional<FingerSpread> spread = ChooseGrasp(kGripper, target, around);
  ASSERT_TRUE(spread.has_value());
  EXPECT_LT(spread->opening, 0.04 + 2 * GripRoomOptions{}.margin);
  EXPECT_GE(spread->opening, 0.04 + 2 * GripRoomOptions{}.min_margin);
  EXPECT_GE(RoomAround(kGripper, target, *spread, around), GripRoomOptions{}.room - 1e-9);
}

TEST(GripRoomTest, AnObjectTooWideAlongBothAxesCannotBeGrasped) {
  EXPECT_FALSE(ChooseGrasp(kGripper, {{0, 0}, {0.095, 0.095}}, {}).has_value());
  const std::optional<FingerSpread> long_block = ChooseGrasp(kGripper, {{0, 0}, {0.04, 0.095}}, {});
  ASSERT_TRUE(long_block.has_value());
  EXPECT_EQ(long_block->axis, 0) << "too wide across y, it is taken across x";
}

TEST(GripRoomTest, ASecondTryOpensPastTheDiagonalButNeverOntoANeighbour) {
  const GripRoomOptions options;
  const Footprint block = Square(0.0, 0.0, 0.05);
  const FingerSpread first{1, 0.05 + 2.0 * options.min_margin};
  // Alone: the diagonal (7.1 cm) and the margin each side, enough for the block turned any way.
  EXPECT_NEAR(RetryOpening(kGripper, block, first, {}, options), std::hypot(0.05, 0.05) + 2.0 * options.min_margin, 1e-9);
  // A neighbour 8 mm past the first try's finger: the fingers open only until they touch it.
  const double finger_out = first.opening / 2.0 + kGripper.finger_size.y();
  const std::vector<Footprint> beside = {Square(0.0, finger_out + 0.008 + 0.02, 0.04)};
  const double narrowed = RetryOpening(kGripper, block, first, beside, options);
  EXPECT_NEAR(narrowed, first.opening + 2.0 * 0.008, 0.0015);
  for (const Footprint& finger : FingerFootprints(kGripper, block.centre, {1, narrowed})) {
    EXPECT_GE(Gap(finger, beside[0]), 0.0);
  }
  // A neighbour touching the block: never narrower than the first try.
  const std::vector<Footprint> touching = {Square(0.0, 0.045, 0.04)};
  EXPECT_EQ(RetryOpening(kGripper, block, first, touching, options), first.opening);
  // A large footprint: no wider than the fingers open.
  EXPECT_EQ(RetryOpening(kGripper, Square(0.0, 0.0, 0.08), {1, 0.092}, {}, options), kGripper.max_opening);
}

TEST(GripRoomTest, WhereverThereIsRoomTheChosenFingersKeepIt) {
  // Seeded crowded tables: whenever some spread on some axis leaves the wanted room, the
  // chosen one does too; and it never leaves less room than the default (y, wide open).
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const GripRoomOptions options;
  int crowded = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Footprint target = Square(0.0, 0.0, 0.03 + 0.03 * unit(random));
    std::vector<Footprint> around;
    const int count = 1 + static_cast<int>(unit(random) * 5);
    for (int i = 0; i < count; ++i) {
      const double angle = 2 * M_PI * unit(random), distance = 0.05 + 0.06 * unit(random);
      around.push_back(Square(distance * std::cos(angle), distance * std::sin(angle), 0.03 + 0.03 * unit(random)));
    }
    const std::optional<FingerSpread> chosen = ChooseGrasp(kGripper, target, around, options);
    ASSERT_TRUE(chosen.has_value());
    const double room = RoomAround(kGripper, target, *chosen, around);
    bool some_room = false;
    for (int axis = 0; axis < 2; ++axis) {
      for (double margin = options.min_margin; margin <= options.margin + 1e-9; margin += 0.0005) {
        some_room |= RoomAround(kGripper, target, {axis, target.size[axis] + 2 * margin}, around) >= options.room;
      }
    }
    if (some_room) {
      EXPECT_GE(room, options.room - 1e-9) << "trial " << trial;
    }
    const FingerSpread wide{1, target.size.y() + 2 * options.margin};
    EXPECT_GE(room, std::min(options.room, RoomAround(kGripper, target, wide, around)) - 1e-9) << "trial " << trial;
    crowded += RoomAround(kGripper, target, wide, around) < options.room;
  }
  EXPECT_GT(crowded, 50) << "the tables are crowded enough to matter";
}

}  // namespace
}  // namespace simrip
