// SimRip — regions cut by colour. Drawn frames: two or three tokens touching in the image come
// apart whatever their colours (blue and purple, the closest, included); one token shaded
// across its faces, or with the arm's grey over it, stays whole. The plant's own frames of
// seeded piles and neighbours: every part shows one token, and no token is cut in two.
#include "sensing/colour_split.hpp"

#include <array>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "plant/scenarios/layout.hpp"
#include "plant/true_drawing.hpp"
#include "render/palette.hpp"
#include "render/render.hpp"
#include "robot/vantage.hpp"
#include "sensing/background_colours.hpp"
#include "sensing/lab.hpp"

namespace simrip::sensing {
namespace {

constexpr int kMinArea = 50;
const std::array<const char*, 5> kTokenColours = {"red", "green", "blue", "yellow", "purple"};

cv::Scalar Bgr(const std::array<std::uint8_t, 3>& rgb, double light = 1.0) {
  return {rgb[2] * light, rgb[1] * light, rgb[0] * light};
}

cv::Scalar TokenBgr(const char* name, double light = 1.0) { return Bgr(TokenColour(name).rgb, light); }

//! A frame of the table's colour and the foreground mask of what is drawn on it.
struct Drawn {
  cv::Mat bgr{240, 320, CV_8UC3, Bgr(render::kTableColour)};
  cv::Mat mask{240, 320, CV_8UC1, cv::Scalar(0)};

  void Disc(cv::Point centre, int radius, const cv::Scalar& colour) {
    cv::circle(bgr, centre, radius, colour, cv::FILLED, cv::LINE_AA);
    cv::circle(mask, centre, radius, 255, cv::FILLED);
  }
  //! A disc lit from its left: its colour from `darkest` of full light on the right to full.
  void ShadedDisc(cv::Point centre, int radius, const char* colour, double darkest) {
    for (int x = centre.x - radius; x <= centre.x + radius; ++x) {
      const double light = 1.0 - (1.0 - darkest) * (x - centre.x + radius) / (2.0 * radius);
      const int half = static_cast<int>(std::sqrt(double(radius * radius - (x - centre.x) * (x - centre.x))));
      cv::line(bgr, {x, centre.y - half}, {x, centre.y + half}, TokenBgr(colour, light));
      cv::line(mask, {x, centre.y - half}, {x, centre.y + half}, 255);
    }
  }

  std::vector<Region> Split(cv::Mat& labels) const {
    const std::vector<Region> found = FindRegions(mask, kMinArea, labels);
    return SplitByColour(ToLab(bgr), labels, found, kMinArea);
  }
};

int PixelsLabelled(const cv::Mat& labels, int label) { return cv::countNonZero(labels == label); }

class TwoColours : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(TwoColours, TouchingTokensComeApartEachWithItsOwnPixels) {
  const auto [first, second] = GetParam();
  Drawn drawn;
  drawn.Disc({120, 120}, 30, TokenBgr(kTokenColours[first]));
  drawn.Disc({120 + 30 + 22, 120}, 22, TokenBgr(kTokenColours[second]));  // touching: one region
  cv::Mat labels;
  ASSERT_EQ(FindRegions(drawn.mask, kMinArea, labels).size(), 1u);
  const auto parts = drawn.Split(labels);
  ASSERT_EQ(parts.size(), 2u) << kTokenColours[first] << " beside " << kTokenColours[second];
  std::map<int, const Region*> by_size;
  for (const Region& part : parts) by_size[part.area] = &part;
  const Region& small = *by_size.begin()->second;
  const Region& large = *by_size.rbegin()->second;
  EXPECT_NEAR(large.centroid.x, 120.0, 1.5);
  EXPECT_NEAR(small.centroid.x, 172.0, 1.5);
  EXPECT_NEAR(large.area, CV_PI * 30 * 30, 0.08 * CV_PI * 30 * 30);
  EXPECT_NEAR(small.area, CV_PI * 22 * 22, 0.08 * CV_PI * 22 * 22);
  for (const Region& part : parts) {
    EXPECT_EQ(PixelsLabelled(labels, part.label), part.area);
    EXPECT_EQ(part.cut_from, 1) << "both parts name the region they were cut from";
  }
  EXPECT_EQ(PixelsLabelled(labels, 1), 0) << "the merged region's label is gone";
}

std::vector<std::pair<int, int>> ColourPairs() {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < 5; ++a) {
    for (int b = a + 1; b < 5; ++b) pairs.emplace_back(a, b);
  }
  return pairs;
}

INSTANTIATE_TEST_SUITE_P(EveryPairOfTokenColours, TwoColours, ::testing::ValuesIn(ColourPairs()));

TEST(ColourSplitTest, AShadedTokenStaysOneRegionWithEveryPixel) {
  for (const char* colour : kTokenColours) {
    Drawn drawn;
    drawn.ShadedDisc({160, 120}, 40, colour, 0.35);
    cv::Mat labels;
    const auto parts = drawn.Split(labels);
    ASSERT_EQ(parts.size(), 1u) << colour;
    EXPECT_EQ(parts[0].cut_from, 0) << colour;
    EXPECT_EQ(parts[0].area, cv::countNonZero(drawn.mask)) << colour;
  }
}

TEST(ColourSplitTest, TheArmsGreyOverATokenLeavesItOneRegion) {
  Drawn drawn;
  drawn.Disc({160, 120}, 35, TokenBgr("red"));
  const cv::Rect arm(150, 20, 20, 110);
  drawn.bgr(arm).setTo(Bgr(render::kArmColour));
  drawn.mask(arm).setTo(255);
  cv::Mat labels;
  const auto parts = drawn.Split(labels);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].area, cv::countNonZero(drawn.mask)) << "grey pixels stay with a region that is not cut";
}

TEST(ColourSplitTest, APileOfThreeColoursComesApartInThree) {
  Drawn drawn;
  drawn.Disc({160, 170}, 40, TokenBgr("green"));
  drawn.Disc({160, 110}, 30, TokenBgr("blue"));
  drawn.Disc({160, 65}, 20, TokenBgr("yellow"));
  cv::Mat labels;
  const auto parts = drawn.Split(labels);
  ASSERT_EQ(parts.size(), 3u);
  for (const Region& part : parts) EXPECT_EQ(PixelsLabelled(labels, part.label), part.area);
}

TEST(ColourSplitTest, FramesAndLabelsThatDoNotFitAreRefused) {
  Drawn drawn;
  cv::Mat labels;
  const auto found = FindRegions(drawn.mask, kMinArea, labels);
  cv::Mat wrong_size(10, 10, CV_32SC1, cv::Scalar(0));
  EXPECT_THROW(SplitByColour(ToLab(drawn.bgr), wrong_size, found, kMinArea), std::invalid_argument);
  cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(SplitByColour(grey, labels, found, kMinArea), std::invalid_argument);
}

//! Two tokens, one on the other or side by side, seen by the head camera from a seeded vantage.
struct PairScene {
  std::vector<PlantObjectSpec> tokens;
  JointVector pose;
};

PairScene RandomPair(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector2d at(-0.25 + 0.2 * unit(random), -0.15 + 0.3 * unit(random));
  const int first = static_cast<int>(random() % 5);
  const int second = (first + 1 + static_cast<int>(random() % 4)) % 5;
  PairScene scene;
  for (int i = 0; i < 2; ++i) {
    PlantObjectSpec& token = scene.tokens.emplace_back();
    token.shape = i == 1 && unit(random) < 0.5 ? PlantShape::kBall : PlantShape::kBlock;  // a ball only on top
    token.size = Eigen::Vector3d::Constant(0.03 + 0.03 * unit(random));
    token.colour = TokenColour(kTokenColours[i == 0 ? first : second]);
  }
  const double below = scene.tokens[0].size.x(), above = scene.tokens[1].size.x();
  scene.tokens[0].position = {at.x(), at.y(), below / 2.0};
  if (seed % 2 == 0) {
    scene.tokens[1].position = {at.x(), at.y(), below + above / 2.0};
  } else {
    const double heading = 2.0 * CV_PI * unit(random);
    const double apart = (below + above) / 2.0 + 0.002;
    scene.tokens[1].position = {at.x() + apart * std::cos(heading), at.y() + apart * std::sin(heading), above / 2.0};
  }
  VantageOptions options;
  options.tilts = {0.5 * unit(random)};  // from above or leaning back: the pile's side in view
  scene.pose = SolveVantage(ArmModel::Ripley(), {at.x(), at.y(), 0.0}, JointVector::Zero(), options).ik.q;
  return scene;
}

class RenderedPairs : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(RenderedPairs, EveryPartShowsOneTokenAndNoTokenIsCutInTwo) {
  const PairScene scene = RandomPair(GetParam());
  PlantConfig config;
  config.initial_angles = scene.pose;
  config.seed = GetParam();
  Plant bare(config);
  HeadCamera camera({}, config.arm, GetParam());
  BackgroundColours background;
  background.Learn(ToLab(camera.Capture(bare, 0).image));
  Plant plant(config);
  for (const PlantObjectSpec& token : scene.tokens) plant.AddObject(token);
  const cv::Mat lab = ToLab(camera.Capture(plant, 0).image);
  const auto truth = render::RenderWithIds(TrueDrawing(plant), {camera.intrinsics(), PlantTruth(plant).camera_pose()});
  ASSERT_TRUE(truth.has_value()) << truth.error();

  cv::Mat foreground, labels;
  background.Segment(lab, foreground);
  const auto parts = SplitByColour(lab, labels, FindRegions(foreground, kMinArea, labels), kMinArea);
  std::map<int, int> regions_of_token;  // primitive id of a token -> parts it dominates
  for (const Region& part : parts) {
    std::map<int, int> pixels_of;
    for (int row = part.box.y; row < part.box.y + part.box.height; ++row) {
      for (int col = part.box.x; col < part.box.x + part.box.width; ++col) {
        if (labels.at<int>(row, col) == part.label) ++pixels_of[truth->ids.at<int>(row, col)];
      }
    }
    const auto dominant = std::max_element(pixels_of.begin(), pixels_of.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
    const bool token = dominant->first >= 1 && dominant->first <= 2;  // TrueDrawing: the table, then the tokens
    if (!token) continue;  // the arm's own fingers or links in view
    EXPECT_GE(dominant->second, 0.9 * part.area) << "a part mixes tokens: seed " << GetParam();
    ++regions_of_token[dominant->first];
  }
  for (int id = 1; id <= 2; ++id) {
    const int visible = cv::countNonZero(truth->ids == id);
    if (visible < 300) continue;  // hidden under the other, or nearly
    EXPECT_EQ(regions_of_token[id], 1) << "token " << id << " (" << visible << " px) in " << regions_of_token[id]
                                       << " parts: seed " << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Seeded, RenderedPairs, ::testing::Range<std::uint64_t>(1, 25));

}  // namespace
}  // namespace simrip::sensing
