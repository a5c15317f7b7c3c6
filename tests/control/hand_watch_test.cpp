// SimRip — the robot's watch on the user's hand: when a way comes near the hand, and how long
// a hand once seen is believed there.
#include "control/hand_watch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace simrip {
namespace {

HandNews Seen(const HandZone& zone) { return {zone, nullptr}; }

//! A frame without the hand whose view takes in everything (true) or nothing (false).
HandNews NoneSeen(bool view_takes_in_its_place) {
  return {std::nullopt, [view_takes_in_its_place](const Eigen::Vector3d&) { return view_takes_in_its_place; }};
}

//! The least horizontal distance from `hand` to the way's points below `ceiling`, sampled
//! finely; infinite when the whole way is higher.
double SampledDistanceBelow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector2d& hand,
                            double ceiling) {
  constexpr int kSamples = 4000;
  double least = 1e9;
  for (int i = 0; i <= kSamples; ++i) {
    const Eigen::Vector3d p = from + (to - from) * (static_cast<double>(i) / kSamples);
    if (p.z() < ceiling) least = std::min(least, (p.head<2>() - hand).norm());
  }
  return least;
}

TEST(HandWatchTest, AWayIsInTheHandsWayWhereItRunsBelowTheCeilingWithinTheClearance) {
  const HandWatchOptions options;
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> x(-0.4, 0.2), y(-0.45, 0.45), z(0.0, 0.45), radius(0.06, 0.12);
  int in_the_way = 0, clear = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    HandWatch watch(options);
    const HandZone zone{{x(random), y(random)}, radius(random)};
    watch.See(Seen(zone));
    const Eigen::Vector3d from(x(random), y(random), z(random)), to(x(random), y(random), z(random));
    const double distance = SampledDistanceBelow(from, to, zone.centre, options.ceiling);
    const double limit = zone.radius + options.clearance;
    if (std::abs(distance - limit) < 0.001) continue;  // too near the edge for the sampling to judge
    const bool expected = distance < limit;
    EXPECT_EQ(watch.InTheWay(from, to), expected) << "trial " << trial;
    (expected ? in_the_way : clear) += 1;
  }
  // Both answers were put to the test, many times.
  EXPECT_GT(in_the_way, 200);
  EXPECT_GT(clear, 200);
}

TEST(HandWatchTest, AStillArmIsJudgedByWhereItIs) {
  HandWatch watch;
  watch.See(Seen(HandZone{{0.0, 0.0}, 0.06}));
  EXPECT_TRUE(watch.InTheWay({0.1, 0.0, 0.1}, {0.1, 0.0, 0.1}));
  EXPECT_FALSE(watch.InTheWay({0.12, 0.0, 0.1}, {0.12, 0.0, 0.1}));
  EXPECT_FALSE(watch.InTheWay({0.0, 0.0, 0.3}, {0.0, 0.0, 0.3})) << "over the hand, above the ceiling";
}

TEST(HandWatchTest, AZoneIsNeverSmallerThanAPalmNorLargerThanAHandsReach) {
  const HandWatchOptions options;
  HandWatch watch(options);
  watch.See(Seen(HandZone{{0.0, 0.0}, 0.01}));
  EXPECT_DOUBLE_EQ(watch.hand()->radius, options.least_radius);
  watch.See(Seen(HandZone{{0.0, 0.0}, 4.0}));  // a box cast near the horizon
  EXPECT_DOUBLE_EQ(watch.hand()->radius, options.most_radius);
  EXPECT_FALSE(watch.InTheWay({0.5, 0.0, 0.1}, {0.5, 0.3, 0.1}));
}

TEST(HandWatchTest, AHandSeenCountsAsThereUntilThreeFramesInARowThatTakeInItsPlaceShowNone) {
  HandWatch watch;
  const Eigen::Vector3d over(0.0, 0.0, 0.1);
  EXPECT_FALSE(watch.InTheWay(over, over)) << "no hand seen yet";
  watch.See(Seen(HandZone{{0.0, 0.0}, 0.06}));
  watch.See(NoneSeen(true));
  watch.See(NoneSeen(true));
  EXPECT_TRUE(watch.InTheWay(over, over)) << "two missed frames";
  watch.See(Seen(HandZone{{0.02, 0.0}, 0.06}));  // seen again: the count starts over
  watch.See(NoneSeen(true));
  watch.See(NoneSeen(false));  // looking elsewhere: the count starts over too
  watch.See(NoneSeen(true));
  watch.See(NoneSeen(true));
  EXPECT_TRUE(watch.hand().has_value());
  EXPECT_DOUBLE_EQ(watch.hand()->centre.x(), 0.02);
  watch.See(NoneSeen(true));
  EXPECT_FALSE(watch.hand().has_value());
  EXPECT_FALSE(watch.InTheWay(over, over));
}

TEST(HandWatchTest, AHandOutOfViewIsGivenUpOnlyAfterFiveSecondsUnseen) {
  const HandWatchOptions options;
  HandWatch watch(options);
  watch.See(Seen(HandZone{{0.1, 0.0}, 0.06}));
  for (int frame = 1; frame < options.unseen_frames_to_forget; ++frame) {
    watch.See(frame % 2 == 0 ? NoneSeen(false) : HandNews{});  // out of view, or no camera at all
    ASSERT_TRUE(watch.hand().has_value()) << "frame " << frame;
  }
  watch.See(NoneSeen(false));
  EXPECT_FALSE(watch.hand().has_value());
}

TEST(HandWatchTest, ItsPlaceIsInViewOnlyWhenTheViewTakesInTheWholeColumnAHandCouldStandIn) {
  const HandWatchOptions options;
  HandWatch watch(options);
  watch.See(Seen(HandZone{{0.1, 0.2}, 0.06}));
  // A view that takes in the table under the hand but not the height of a hand at rest.
  const HandNews low_view{std::nullopt, [&](const Eigen::Vector3d& p) { return p.z() < options.high; }};
  for (int frame = 0; frame < 10; ++frame) watch.See(low_view);
  EXPECT_TRUE(watch.hand().has_value());
  const HandNews whole{std::nullopt, [&](const Eigen::Vector3d& p) {
                         return (p.head<2>() - Eigen::Vector2d(0.1, 0.2)).norm() < 1e-12 && p.z() >= options.low &&
                                p.z() <= options.high;
                       }};
  for (int frame = 0; frame < options.frames_to_forget; ++frame) watch.See(whole);
  EXPECT_FALSE(watch.hand().has_value());
}

}  // namespace
}  // namespace simrip
