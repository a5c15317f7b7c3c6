// SimRip — tests of the soak's random tabletops: the same seed gives the same table, every
// table is a valid scene of tokens apart within the reach, and seeds differ.
#include "soak/random_tabletop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/scenarios/scene_file.hpp"

namespace simrip {
namespace {

TEST(RandomTabletopTest, EachSeedGivesOneValidTableOfTokensApartWithinTheReach) {
  const TabletopSpread spread;
  std::set<std::string> layouts;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scene scene = RandomTabletop(seed);
    EXPECT_EQ(scene, RandomTabletop(seed)) << "seed " << seed;
    EXPECT_FALSE(ValidateScene(scene).has_value()) << "seed " << seed << ": " << ValidateScene(scene)->message();
    EXPECT_GE(static_cast<int>(scene.objects.size()), spread.min_tokens) << "seed " << seed;
    EXPECT_LE(static_cast<int>(scene.objects.size()), spread.max_tokens) << "seed " << seed;
    for (const SceneObject& object : scene.objects) {
      EXPECT_GE(object.size.x(), 0.03 - 1e-12);
      EXPECT_LE(object.size.x(), 0.06 + 1e-12);
      EXPECT_GE(object.position.x(), spread.x_min);
      EXPECT_LE(object.position.x(), spread.x_max);
      EXPECT_LE(std::abs(object.position.y()), spread.y_max);
      EXPECT_GE(object.mass, 0.02);
      EXPECT_LE(object.mass, 0.5);
    }
    layouts.insert(SceneToJson(scene));
  }
  EXPECT_EQ(layouts.size(), 40u) << "every seed its own table";
}

TEST(RandomTabletopTest, OnOddSeedsTheUserPushesTheOutermostTokenOffItsSideAmidTheCommands) {
  const TabletopSpread spread;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scene scene = RandomTabletop(seed);
    const auto pushes = std::ranges::count(scene.actions, SceneAction::Kind::kPush, &SceneAction::kind);
    if (seed % 2 == 0) {
      EXPECT_EQ(pushes, 0) << "seed " << seed;
      continue;
    }
    ASSERT_EQ(pushes, 1) << "seed " << seed;
    const SceneAction& push = *std::ranges::find(scene.actions, SceneAction::Kind::kPush, &SceneAction::kind);
    EXPECT_TRUE(push.amid_commands) << "it must not hold the clock before the robot's first command";
    EXPECT_GE(push.at, spread.push_from);
    EXPECT_LE(push.at, spread.push_until);
    const auto pushed = std::ranges::find(scene.objects, push.object, &SceneObject::name);
    ASSERT_NE(pushed, scene.objects.end());
    for (const SceneObject& other : scene.objects) EXPECT_LE(std::abs(other.position.y()), std::abs(pushed->position.y()));
    EXPECT_GT(std::abs(push.point.y()), 0.6) << "past the table's side edge";
    EXPECT_GT(push.point.y() * pushed->position.y(), 0.0) << "off the side it is nearest";
  }
}

TEST(RandomTabletopTest, OnEverySeedTheUserHoldsAHandOverTokensAmidTheCommandsInTimeOrder) {
  const TabletopSpread spread;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scene scene = RandomTabletop(seed);
    int hovers = 0;
    for (std::size_t i = 0; i < scene.actions.size(); ++i) {
      const SceneAction& action = scene.actions[i];
      if (i > 0) EXPECT_GE(action.at, scene.actions[i - 1].at) << "seed " << seed << ": the hand's queue runs in time order";
      EXPECT_LE(action.at + action.seconds, scene.seconds) << "seed " << seed;
      if (action.kind != SceneAction::Kind::kHover) continue;
      ++hovers;
      EXPECT_TRUE(action.amid_commands);
      EXPECT_DOUBLE_EQ(action.seconds, spread.hover_seconds);
      EXPECT_GE(action.at, spread.push_from);
      EXPECT_LE(action.at, spread.push_until);
      // Over a token's place, clear of its top.
      const auto below = std::ranges::find_if(scene.objects, [&](const SceneObject& o) {
        return (o.position - action.point.head<2>()).norm() < 1e-12;
      });
      ASSERT_NE(below, scene.objects.end()) << "seed " << seed;
      // The fingers hang 5 cm below the palm's centre; the tallest token is 6 cm.
      EXPECT_GT(action.point.z() - 0.05, 0.06 + 0.02) << "the fingers would strike a token";
    }
    EXPECT_EQ(hovers, spread.hovers) << "seed " << seed;
  }
}

}  // namespace
}  // namespace simrip
