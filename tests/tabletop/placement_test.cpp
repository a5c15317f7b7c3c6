// SimRip — the set-down spot of each placement, as geometry: seeded random tables with an arm
// that reaches everywhere in the workspace and fingers that take no room, so each relation's
// own rule is what is checked; refusals name what is in the way.
#include "tabletop/placement.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "robot/arm_model.hpp"

namespace simrip {
namespace {

//! Reaches every spot; the fingers take no room beyond the held object's own outline.
SetDownCheck Unhindered(const Outline& held) {
  return {[](const Eigen::Vector2d&) { return true; },
          [held](const Eigen::Vector2d& spot, std::span<const Outline> others) {
            double room = std::numeric_limits<double>::infinity();
            for (const Outline& other : others) room = std::min(room, OutlineGap({spot, held.size, held.round}, other));
            return room;
          }};
}

class Tables {
 public:
  explicit Tables(std::uint64_t seed) : random_(seed) {}
  double Uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }
  Outline Token(const Eigen::Vector2d& at) {
    const bool round = Uniform(0, 1) < 0.5;
    const double size = Uniform(0.03, 0.06);
    return {at, round ? Eigen::Vector2d::Constant(size) : Eigen::Vector2d(size, Uniform(0.03, 0.06)), round};
  }
  //! A point well inside the workspace, so a spot beside it stays inside too.
  Eigen::Vector2d Inside() { return {Uniform(kWorkspaceXMin + 0.12, kWorkspaceXMax - 0.12), Uniform(-0.3, 0.3)}; }
  //! `from` moved `distance` in a random direction.
  Eigen::Vector2d Around(const Eigen::Vector2d& from, double distance) {
    const double a = Uniform(0, 2 * std::numbers::pi);
    return from + distance * Eigen::Vector2d(std::cos(a), std::sin(a));
  }

 private:
  std::mt19937_64 random_;
};

//! A held token picked up 12-20 cm from a reference token, the viewer across the table.
PlacementScene SceneOf(Tables& tables) {
  PlacementScene scene;
  const Eigen::Vector2d reference = tables.Inside();
  scene.references.push_back({tables.Token(reference), "o2"});
  scene.held = {tables.Token(tables.Around(reference, tables.Uniform(0.12, 0.2))), "o1"};
  scene.viewer = {0.8, tables.Uniform(-0.3, 0.3)};
  scene.viewer_name = "the user";
  return scene;
}

Eigen::Vector2d Unit(const Eigen::Vector2d& v) { return v.normalized(); }

TEST(PlacementTest, OutlineGapIsTheLeastDistanceBetweenBoxesAndCircles) {
  // Against a brute-force search over points of both outlines, seeded.
  Tables tables(3);
  for (int trial = 0; trial < 150; ++trial) {
    const Outline a = tables.Token(Eigen::Vector2d::Zero());
    const Outline b = tables.Token(tables.Around(Eigen::Vector2d::Zero(), tables.Uniform(0.06, 0.12)));
    const auto edge = [](const Outline& o, double s) -> Eigen::Vector2d {
      const double angle = s * 2 * std::numbers::pi;
      if (o.round) return o.centre + o.size.x() / 2 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));  // a ray from the centre to the box's edge
      const double t = std::min(o.size.x() / 2 / std::max(1e-12, std::abs(d.x())), o.size.y() / 2 / std::max(1e-12, std::abs(d.y())));
      return o.centre + t * d;
    };
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 300; ++i) {
      for (int j = 0; j < 300; ++j) least = std::min(least, (edge(a, i / 300.0) - edge(b, j / 300.0)).norm());
    }
    if (least > 1e-3) {
      EXPECT_NEAR(OutlineGap(a, b), least, 1e-3) << "trial " << trial;
    }
  }
  EXPECT_LT(OutlineGap({{0, 0}, {0.04, 0.04}, true}, {{0.03, 0}, {0.04, 0.04}, false}), 0.0) << "overlapping";
}

TEST(PlacementTest, NextToLeavesTwoCentimetresOnTheSideWhereTheObjectWas) {
  Tables tables(5);
  for (int trial = 0; trial < 200; ++trial) {
    const PlacementScene scene = SceneOf(tables);
    const Outline& other = scene.references[0].outline;
    const auto spot = PlacementSpot(Placement::kNextTo, scene, Unhindered(scene.held.outline));
    ASSERT_TRUE(spot.has_value()) << spot.error();
    EXPECT_NEAR(OutlineGap({*spot, scene.held.outline.size, scene.held.outline.round}, other), kBesideGap, 1e-6);
    const Eigen::Vector2d was = Unit(scene.held.outline.centre - other.centre);
    EXPECT_GT(Unit(*spot - other.centre).dot(was), 0.999) << "trial " << trial << ": straight toward where it was";
  }
}

TEST(PlacementTest, TheSidesAreTheViewersAndTheUsersLeftIsTheRobotsRight) {
  Tables tables(7);
  for (int trial = 0; trial < 100; ++trial) {
    PlacementScene scene = SceneOf(tables);
    const Outline& other = scene.references[0].outline;
    const Eigen::Vector2d gaze = Unit(other.centre - scene.viewer);
    const Eigen::Vector2d left(-gaze.y(), gaze.x());
    const std::pair<Placement, Eigen::Vector2d> sides[] = {
        {Placement::kLeftOf, left}, {Placement::kRightOf, -left}, {Placement::kInFrontOf, -gaze}, {Placement::kBehind, gaze}};
    for (const auto& [placement, side] : sides) {
      const auto spot = PlacementSpot(placement, scene, Unhindered(scene.held.outline));
      ASSERT_TRUE(spot.has_value()) << spot.error();
      EXPECT_GT(Unit(*spot - other.centre).dot(side), 0.999) << "trial " << trial << " " << PlacementName(placement);
      EXPECT_NEAR(OutlineGap({*spot, scene.held.outline.size, scene.held.outline.round}, other), kBesideGap, 1e-6);
    }
  }
  // The user faces the robot across the table: the user's left of a token is the robot's right.
  PlacementScene scene = SceneOf(tables);
  scene.references[0].outline.centre = {-0.1, 0.0};
  scene.viewer = {0.8, 0.0};
  const auto users_left = PlacementSpot(Placement::kLeftOf, scene, Unhindered(scene.held.outline));
  scene.viewer = {-0.55, 0.0};
  const auto robots_right = PlacementSpot(Placement::kRightOf, scene, Unhindered(scene.held.outline));
  ASSERT_TRUE(users_left && robots_right);
  EXPECT_LT(users_left->y(), -0.02);
  EXPECT_NEAR((*users_left - *robots_right).norm(), 0.0, 1e-6);
}

TEST(PlacementTest, ANamedSideTakenIsRefusedNamingWhatIsInTheWayAndNextToTurnsToAFreeSide) {
  Tables tables(9);
  for (int trial = 0; trial < 50; ++trial) {
    PlacementScene scene = SceneOf(tables);
    const Outline& other = scene.references[0].outline;
    const Eigen::Vector2d gaze = Unit(other.centre - scene.viewer);
    const Eigen::Vector2d free = *PlacementSpot(Placement::kBehind, scene, Unhindered(scene.held.outline));
    scene.around.push_back({{free + gaze * 0.01, {0.04, 0.04}, false}, "o4"});
    const auto behind = PlacementSpot(Placement::kBehind, scene, Unhindered(scene.held.outline));
    ASSERT_FALSE(behind.has_value()) << "trial " << trial;
    EXPECT_NE(behind.error().find("no room behind o2 as the user sees it: o4 is in the way"), std::string::npos) << behind.error();
    // Where it was is taken too: next to goes round to a side with room.
    const Eigen::Vector2d toward = *PlacementSpot(Placement::kNextTo, PlacementScene{scene.held, scene.references, {}, scene.viewer, ""},
                                                  Unhindered(scene.held.outline));
    scene.around.push_back({{toward, {0.04, 0.04}, false}, "o5"});
    const auto next_to = PlacementSpot(Placement::kNextTo, scene, Unhindered(scene.held.outline));
    ASSERT_TRUE(next_to.has_value()) << next_to.error();
    const Outline placed{*next_to, scene.held.outline.size, scene.held.outline.round};
    EXPECT_NEAR(OutlineGap(placed, other), kBesideGap, 1e-6);
    for (const NamedOutline& blocker : scene.around) EXPECT_GE(OutlineGap(placed, blocker.outline), 0.01 - 1e-9);
  }
}

TEST(PlacementTest, BetweenIsTheMidpointWhenThereIsRoomAndRefusedSayingHowMuchWhenNot) {
  Tables tables(11);
  for (int trial = 0; trial < 100; ++trial) {
    PlacementScene scene = SceneOf(tables);
    const double apart = tables.Uniform(0.0, 0.14);
    scene.references.push_back({tables.Token(tables.Around(scene.references[0].outline.centre, 0.06 + apart)), "o3"});
    const Outline a = scene.references[0].outline, b = scene.references[1].outline;
    const Eigen::Vector2d mid = (a.centre + b.centre) / 2;
    const Outline there{mid, scene.held.outline.size, scene.held.outline.round};
    const bool room = std::min(OutlineGap(there, a), OutlineGap(there, b)) >= 0.005;
    const auto spot = PlacementSpot(Placement::kBetween, scene, Unhindered(scene.held.outline));
    ASSERT_EQ(spot.has_value(), room) << "trial " << trial << ": " << (spot ? "" : spot.error());
    if (room) {
      EXPECT_NEAR((*spot - mid).norm(), 0.0, 1e-9);
    } else {
      EXPECT_NE(spot.error().find("no room between o2 and o3 for o1: they are "), std::string::npos) << spot.error();
      EXPECT_NE(spot.error().find(" apart and it needs "), std::string::npos) << spot.error();
    }
  }
}

TEST(PlacementTest, AwayFromIsAtLeastFifteenCentimetresFurtherAndOnTheTable) {
  Tables tables(13);
  for (int trial = 0; trial < 200; ++trial) {
    PlacementScene scene = SceneOf(tables);
    // Anywhere on the workspace, up to its edges: away from may have to turn.
    scene.references[0].outline.centre = {tables.Uniform(kWorkspaceXMin, kWorkspaceXMax), tables.Uniform(-kWorkspaceHalfY, kWorkspaceHalfY)};
    scene.held.outline.centre = tables.Around(scene.references[0].outline.centre, tables.Uniform(0.08, 0.2));
    const Eigen::Vector2d other = scene.references[0].outline.centre;
    const auto spot = PlacementSpot(Placement::kAwayFrom, scene, Unhindered(scene.held.outline));
    ASSERT_TRUE(spot.has_value()) << spot.error();
    EXPECT_GE((*spot - other).norm(), (scene.held.outline.centre - other).norm() + 0.15) << "trial " << trial;
    EXPECT_LE(std::abs(spot->y()), kWorkspaceHalfY);
    EXPECT_GE(spot->x(), kWorkspaceXMin);
    EXPECT_LE(spot->x(), kWorkspaceXMax);
  }
}

TEST(PlacementTest, TheOtherSideMirrorsAcrossTheViewersLineOfSight) {
  Tables tables(17);
  int across = 0, past = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const PlacementScene scene = SceneOf(tables);
    const Outline& other = scene.references[0].outline;
    const Eigen::Vector2d gaze = Unit(other.centre - scene.viewer);
    const Eigen::Vector2d left(-gaze.y(), gaze.x());
    const Eigen::Vector2d from = scene.held.outline.centre - other.centre;
    const auto spot = PlacementSpot(Placement::kOtherSideOf, scene, Unhindered(scene.held.outline));
    if (!spot) {  // only where the mirror leaves the workspace
      EXPECT_NE(spot.error().find("outside the workspace"), std::string::npos) << spot.error();
      continue;
    }
    const Eigen::Vector2d to = *spot - other.centre;
    // In line (the outlines overlapping as the viewer sees them): past the other along the line.
    const auto half = [&](const Outline& o) { return o.round ? o.size.x() / 2 : o.size.cwiseProduct(left.cwiseAbs()).sum() / 2; };
    if (std::abs(from.dot(left)) >= half(scene.held.outline) + half(other)) {
      EXPECT_NEAR(to.dot(left), -from.dot(left), 1e-9) << "trial " << trial;
      EXPECT_NEAR(to.dot(gaze), from.dot(gaze), 1e-9) << "trial " << trial;
      ++across;
    } else {
      EXPECT_LT(to.dot(gaze) * from.dot(gaze), 0.0) << "trial " << trial << ": in line, it goes past the other";
      ++past;
    }
  }
  EXPECT_GT(across, 50);
  EXPECT_GT(past, 5);
}

TEST(PlacementTest, NothingGoesOnABallAndNothingOutsideTheWorkspace) {
  Tables tables(19);
  PlacementScene scene = SceneOf(tables);
  scene.references[0].outline.round = true;
  const auto on_ball = PlacementSpot(Placement::kOn, scene, Unhindered(scene.held.outline));
  ASSERT_FALSE(on_ball.has_value());
  EXPECT_EQ(on_ball.error(), "o2 is a ball: nothing stays on top of it");
  scene.references[0].outline.round = false;
  const auto on_block = PlacementSpot(Placement::kOn, scene, Unhindered(scene.held.outline));
  ASSERT_TRUE(on_block.has_value());
  EXPECT_EQ(*on_block, scene.references[0].outline.centre);
  // At the workspace's far edge, behind a token as the robot sees it is off the shared part.
  scene.references[0].outline.centre = {kWorkspaceXMax - 0.01, 0.0};
  scene.viewer = {-0.55, 0.0};
  const auto behind = PlacementSpot(Placement::kBehind, scene, Unhindered(scene.held.outline));
  ASSERT_FALSE(behind.has_value());
  EXPECT_NE(behind.error().find("no room behind o2 as the user sees it: that would be outside the workspace"), std::string::npos)
      << behind.error();
  // An arm that cannot reach there says so.
  scene.references[0].outline.centre = {-0.1, 0.0};
  SetDownCheck short_arm = Unhindered(scene.held.outline);
  short_arm.reachable = [](const Eigen::Vector2d& spot) { return spot.x() < -0.1; };
  const auto far_side = PlacementSpot(Placement::kBehind, scene, short_arm);
  ASSERT_FALSE(far_side.has_value());
  EXPECT_NE(far_side.error().find("the arm cannot set it down there"), std::string::npos) << far_side.error();
}

}  // namespace
}  // namespace simrip
