// SimRip — online colour models: shading is one colour, a nearby hue is another.
#include "sensing/colour_models.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace simrip::sensing {
namespace {

TEST(ColourModelsTest, ShadedRegionsShareAModelAndCloseHuesDoNot) {
  ColourModels models;
  // Means as the crowd's head camera sees them: a lit blue block, a shaded blue ball, purple.
  const int blue = models.Learn({79.0, 172.0, 54.0});
  EXPECT_EQ(models.Learn({68.0, 167.0, 62.0}), blue);
  const int purple = models.Learn({71.0, 175.0, 89.0});
  EXPECT_NE(purple, blue);
  EXPECT_EQ(models.models().size(), 2u);
  EXPECT_EQ(models.Classify({70.0, 175.0, 90.0}), purple);
  EXPECT_EQ(models.Classify({180.0, 119.0, 195.0}), -1) << "yellow is no known colour";
  EXPECT_EQ(models.models()[static_cast<std::size_t>(blue)].regions, 2);
  EXPECT_NEAR(models.models()[static_cast<std::size_t>(blue)].mean[0], 73.5, 1e-9);
}

TEST(ColourModelsTest, TheSpreadLearnedWidensAModel) {
  ColourModels models({.min_sd = {5.0, 2.0, 2.0}, .max_distance = 3.0});
  const int red = models.Learn({100.0, 170.0, 160.0});
  EXPECT_LT(models.Distance(red, {100.0, 170.0, 166.0}), 3.01);
  EXPECT_EQ(models.Classify({100.0, 170.0, 168.0}), -1);
  models.Learn({100.0, 170.0, 164.0});
  models.Learn({100.0, 170.0, 156.0});
  EXPECT_EQ(models.Classify({100.0, 170.0, 168.0}), red) << "red's regions spread 4 units in b";
}

TEST(ColourModelsTest, RejectsBadConfig) {
  EXPECT_THROW(ColourModels({.min_sd = {0.0, 1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(ColourModels({.max_distance = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace simrip::sensing
