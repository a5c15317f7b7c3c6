// SimRip tests — colour words as regions learned from the vision's reports.
#include "clients/language/colour_regions.hpp"

#include <gtest/gtest.h>

namespace simrip::language {
namespace {

ColourRegions Learned() {
  ColourRegions regions;
  regions.Learn("blue", {30, 50, 183});
  regions.Learn("blue", {37, 48, 170});
  regions.Learn("red", {168, 25, 27});
  regions.Learn("green", {24, 131, 39});
  return regions;
}

TEST(ColourRegionsTest, AShadeNearWhatTheVisionCalledBlueIsBlue) {
  const ColourRegions regions = Learned();
  EXPECT_GT(regions.Membership("blue", {40, 60, 160}), 0.9);
  EXPECT_LT(regions.Membership("red", {40, 60, 160}), 0.05);
  EXPECT_EQ(regions.BestWord({40, 60, 160}), "blue");
}

TEST(ColourRegionsTest, BrightnessMattersLessThanHue) {
  const ColourRegions regions = Learned();
  // A darker red (shadow) stays red; a red as bright as the blue does not become blue.
  EXPECT_EQ(regions.BestWord({90, 14, 15}), "red");
  EXPECT_GT(regions.Membership("red", {90, 14, 15}), 0.9);
}

TEST(ColourRegionsTest, AWordNeverReportedHasNoRegion) {
  const ColourRegions regions = Learned();
  EXPECT_FALSE(regions.Knows("black"));
  EXPECT_EQ(regions.Membership("black", {5, 5, 5}), 0.0);
  EXPECT_TRUE(regions.Knows("green"));
}

TEST(ColourRegionsTest, RegionsFollowTheReportsNotFixedThresholds) {
  // A vision that names a colour "teal" teaches the word; the same RGB before any report fits nothing.
  ColourRegions regions = Learned();
  const std::array<int, 3> teal{20, 128, 128};
  EXPECT_FALSE(regions.Knows("teal"));
  regions.Learn("teal", teal);
  EXPECT_EQ(regions.BestWord(teal), "teal");
  EXPECT_GT(regions.Membership("teal", {24, 120, 132}), 0.9);
  EXPECT_EQ(ColourRegions().BestWord(teal), "");
}

TEST(ColourRegionsTest, MembershipsOfOneColourSumToOne) {
  const ColourRegions regions = Learned();
  const std::array<int, 3> between{100, 40, 110};
  double sum = 0.0;
  for (const std::string& word : regions.Words()) sum += regions.Membership(word, between);
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

}  // namespace
}  // namespace simrip::language
