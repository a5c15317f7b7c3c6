// SimRip — connected regions: 8-connectivity, statistics, the minimum area.
#include "sensing/regions.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

TEST(RegionsTest, FindsComponentsWithTheirStatisticsAndDropsSmallOnes) {
  cv::Mat mask = cv::Mat::zeros(100, 120, CV_8UC1);
  mask(cv::Rect(10, 20, 30, 10)).setTo(255);   // 300 px
  mask(cv::Rect(40, 30, 10, 10)).setTo(255);   // touches the first only at a corner: 8-connected
  mask(cv::Rect(80, 70, 4, 4)).setTo(255);     // 16 px: noise
  cv::Mat labels;
  const auto regions = FindRegions(mask, 20, labels);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].area, 400);
  EXPECT_EQ(regions[0].box, cv::Rect(10, 20, 40, 20));
  EXPECT_NEAR(regions[0].centroid.x, (300 * 24.5 + 100 * 44.5) / 400.0, 1e-9);
  EXPECT_EQ(labels.at<int>(25, 15), regions[0].label);
  EXPECT_NE(labels.at<int>(71, 81), 0) << "dropped components keep their labels";
  EXPECT_EQ(FindRegions(mask, 10, labels).size(), 2u);
}

TEST(RegionsTest, RejectsANonMask) {
  cv::Mat labels;
  EXPECT_THROW(FindRegions(cv::Mat(4, 4, CV_8UC3), 1, labels), std::invalid_argument);
}

}  // namespace
}  // namespace simrip::sensing
