// SimRip — region features on drawn shapes: colour moments, corners, round versus square.
#include "sensing/region_features.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

struct Drawn {
  cv::Mat lab = cv::Mat(240, 320, CV_8UC3, cv::Scalar(150, 128, 128));
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
};

std::vector<RegionFeatures> Describe(const Drawn& d) {
  cv::Mat labels;
  const auto regions = FindRegions(d.mask, 20, labels);
  return DescribeRegions(d.lab, labels, regions);
}

TEST(RegionFeaturesTest, MeanAndSpreadOfTheRegionsColour) {
  Drawn d;
  d.mask(cv::Rect(10, 10, 20, 20)).setTo(255);
  d.lab(cv::Rect(10, 10, 10, 20)).setTo(cv::Scalar(100, 170, 160));
  d.lab(cv::Rect(20, 10, 10, 20)).setTo(cv::Scalar(60, 170, 160));  // a shaded half
  const auto f = Describe(d);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].mean_lab[0], 80.0, 1e-9);
  EXPECT_NEAR(f[0].mean_lab[1], 170.0, 1e-9);
  EXPECT_NEAR(f[0].lab_covariance(0, 0), 400.0, 1e-6);
  EXPECT_NEAR(f[0].lab_covariance(1, 1), 0.0, 1e-6);
}

TEST(RegionFeaturesTest, DiscsAndEllipsesAreRoundSquaresAndHexagonsAreSquare) {
  Drawn d;
  cv::circle(d.mask, {40, 40}, 20, 255, cv::FILLED);
  cv::ellipse(d.mask, {120, 40}, {30, 18}, 30.0, 0.0, 360.0, 255, cv::FILLED);
  cv::circle(d.mask, {200, 40}, 11, 255, cv::FILLED);
  cv::rectangle(d.mask, cv::Rect(20, 120, 40, 40), 255, cv::FILLED);
  // A block from above with two side faces in view: a hexagon.
  const std::vector<cv::Point> hexagon{{100, 120}, {140, 120}, {146, 126}, {146, 166}, {106, 166}, {100, 160}};
  cv::fillConvexPoly(d.mask, hexagon, 255);
  cv::RotatedRect tilted({230, 160}, {36, 36}, 25.0f);
  cv::Point2f p[4];
  tilted.points(p);
  const std::vector<cv::Point> diamond(p, p + 4);
  cv::fillConvexPoly(d.mask, diamond, 255);
  const auto f = Describe(d);
  ASSERT_EQ(f.size(), 6u);
  for (const auto& r : f) {
    const bool upper = r.region.centroid.y < 100.0;
    EXPECT_EQ(r.shape, upper ? Shape::kRound : Shape::kSquare)
        << "at " << r.region.centroid << " corners " << r.corners << " fill " << r.rect_fill;
  }
}

// The far 4 cm block of `grounding` (seed 3) as the head camera saw it from low and near after
// a touch and a look: a hexagon whose left corner, rounded by the image's blur, simplified to
// two vertices about every other frame (the outline of such a frame, moved), which a limit of
// 6 corners called round. It is a block.
TEST(RegionFeaturesTest, AHexagonWithOneBluntCornerIsStillSquare) {
  Drawn d;
  std::vector<cv::Point> outline{{506, 66}, {481, 83}, {478, 90}, {484, 122}, {516, 132}, {544, 111}, {541, 73}};
  for (cv::Point& p : outline) p -= cv::Point(400, 0);
  cv::fillConvexPoly(d.mask, outline, 255);
  const auto f = Describe(d);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].corners, 7) << "the blunt corner no longer splits: this test lost its point";
  EXPECT_EQ(f[0].shape, Shape::kSquare) << "corners " << f[0].corners;
}

}  // namespace
}  // namespace simrip::sensing
