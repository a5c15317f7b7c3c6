// SimRip — tests of the soak's random tabletops: the same seed gives the same table, every
// table is a valid scene of tokens apart within the reach, and seeds differ.
#include "soak/random_tabletop.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace simrip
