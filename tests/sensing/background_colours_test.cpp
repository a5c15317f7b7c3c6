// SimRip — the background colour Gaussians: learned from frames with objects in them, only the
// large colours kept, trimmed fits, the lookup table, and plant frames checked against the
// renderer's per-pixel truth — the crowd with its tokens in view, and look_around's head turned
// left and right from where the model was learned.
#include "sensing/background_colours.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"
#include "plant/true_drawing.hpp"
#include "render/render.hpp"
#include "tests/plant/camera_truth.hpp"
#include "tests/sensing/tabletop_frames.hpp"

namespace simrip::sensing {
namespace {

//! A Lab frame of `base` with `n` square patches of `patch` (each `side` px), noise `sd`.
cv::Mat PatchedLab(cv::Vec3b base, cv::Vec3b patch, int n, int side, double sd, cv::RNG& rng) {
  cv::Mat frame(240, 320, CV_16SC3, cv::Scalar(base[0], base[1], base[2]));
  for (int i = 0; i < n; ++i) {
    const cv::Rect r(10 + (i % 8) * 38, 10 + (i / 8) * 38, side, side);
    frame(r).setTo(cv::Scalar(patch[0], patch[1], patch[2]));
  }
  cv::Mat noise(frame.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sd));
  frame += noise;
  cv::Mat lab;
  frame.convertTo(lab, CV_8UC3);
  return lab;
}

double ForegroundShare(const cv::Mat& foreground) {
  return static_cast<double>(cv::countNonZero(foreground)) / static_cast<double>(foreground.total());
}

TEST(BackgroundColoursTest, KeepsTheLargeColourAndNotTheSmallPatchesOnIt) {
  cv::RNG rng(1);
  // 16 patches of 24x24 px, 0.75% of the frame each and 12% together, like tokens on a table.
  const cv::Mat lab = PatchedLab({150, 135, 150}, {100, 180, 170}, 16, 24, 3.0, rng);
  BackgroundColours model;
  model.Learn(lab);
  ASSERT_TRUE(model.trained());
  ASSERT_EQ(model.gaussians().size(), 1u) << "the patches are many but each is small";
  const BackgroundGaussian& g = model.gaussians()[0];
  EXPECT_NEAR(g.mean[0], 150.0, 0.3);
  EXPECT_NEAR(g.mean[1], 135.0, 0.3);
  EXPECT_NEAR(g.fraction, 0.86, 0.02);  // 88% of the pixels, less the blocks cut by a patch's edge
  // sd 3 (9, plus 1/12 for the rounding) and the floor: the trimmed fit is not pulled by the
  // patches' edges.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.covariance(k, k), 9.08 + model.config().min_variance, 0.8) << k;
  EXPECT_TRUE(model.IsBackground({150, 135, 150}));
  EXPECT_FALSE(model.IsBackground({100, 180, 170}));
  cv::Mat foreground;
  model.Segment(lab, foreground);
  EXPECT_NEAR(ForegroundShare(foreground), 16.0 * 24 * 24 / lab.total(), 1e-3);
}

TEST(BackgroundColoursTest, APatchAsLargeAsASurfaceIsBackground) {
  cv::RNG rng(2);
  cv::Mat lab = PatchedLab({150, 135, 150}, {100, 180, 170}, 0, 0, 3.0, rng);
  cv::Mat right = PatchedLab({60, 125, 120}, {0, 0, 0}, 0, 0, 3.0, rng);
  right(cv::Rect(0, 0, 100, 240)).copyTo(lab(cv::Rect(220, 0, 100, 240)));
  BackgroundColours model;
  model.Learn(lab);
  ASSERT_EQ(model.gaussians().size(), 2u);
  EXPECT_NEAR(model.gaussians()[0].mean[0], 150.0, 0.3) << "largest first";
  EXPECT_NEAR(model.gaussians()[1].mean[0], 60.0, 0.3);
  EXPECT_NEAR(model.gaussians()[1].fraction, 100.0 / 320.0, 0.02);
  cv::Mat foreground;
  model.Segment(lab, foreground);
  EXPECT_LT(cv::countNonZero(foreground), 5);
}

TEST(BackgroundColoursTest, TheLookupAgreesWithTheExactDistanceAwayFromTheBound) {
  cv::RNG rng(3);
  // The Gaussians alone: shadows of the background are background too, by design, far from it.
  BackgroundColoursConfig lit_only;
  lit_only.shadows_are_background = false;
  BackgroundColours model(lit_only);
  model.Learn(PatchedLab({150, 135, 150}, {100, 180, 170}, 16, 24, 3.0, rng));
  const double t = model.config().threshold_squared;
  int checked = 0;
  for (int l = 0; l < 256; l += 3) {
    for (int a = 100; a < 170; a += 2) {
      for (int b = 110; b < 190; b += 2) {
        const cv::Vec3b x(l, a, b);
        const double d2 = model.Distance2(cv::Vec3d(l, a, b));
        // A cell is judged at its centre, ≤ 1.5 units away per channel: only near the bound may
        // the two differ.
        if (d2 < 0.6 * t) {
          EXPECT_TRUE(model.IsBackground(x)) << l << " " << a << " " << b;
        } else if (d2 > 1.6 * t) {
          EXPECT_FALSE(model.IsBackground(x)) << l << " " << a << " " << b;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

cv::Vec3b LabOf(cv::Vec3d bgr) {
  cv::Mat one(1, 1, CV_8UC3, cv::Scalar(std::clamp(bgr[0], 0.0, 255.0), std::clamp(bgr[1], 0.0, 255.0),
                                        std::clamp(bgr[2], 0.0, 255.0)));
  cv::Mat lab;
  cv::cvtColor(one, lab, cv::COLOR_BGR2Lab);
  return lab.at<cv::Vec3b>(0);
}

TEST(BackgroundColoursTest, TheTableInShadowIsBackgroundAndATokenInShadowIsNot) {
  const cv::Vec3d table(105, 140, 170);  // BGR of the renderer's table
  cv::RNG rng(4);
  const cv::Vec3b table_lab = LabOf(table);
  BackgroundColoursConfig config;
  config.shadows_are_background = true;
  BackgroundColours model(config);
  model.Learn(PatchedLab(table_lab, {100, 180, 170}, 16, 24, 2.0, rng));
  ASSERT_EQ(model.gaussians().size(), 1u);
  // The table under any share of the light from a fifth up is still the table.
  for (const double share : {0.22, 0.3, 0.45, 0.6, 0.8, 0.95}) {
    EXPECT_TRUE(model.IsBackground(LabOf(share * table))) << share;
    // With a sensor's noise on it, away from the darkest shadow the model takes.
    for (int i = 0; i < 20 && share >= 0.3; ++i) {
      const cv::Vec3d noise(rng.gaussian(2.0), rng.gaussian(2.0), rng.gaussian(2.0));
      EXPECT_TRUE(model.IsBackground(LabOf(share * table + noise))) << share << " with noise";
    }
  }
  EXPECT_FALSE(model.IsBackground(LabOf(0.1 * table))) << "darker than any room's ambient";
  // A tint the shadow cannot give: 25 units more blue than the darkened table.
  EXPECT_FALSE(model.IsBackground(LabOf(0.5 * table + cv::Vec3d(25, 0, 0))));
  // Every token colour, lit or in shadow, is an object.
  for (const cv::Vec3d& token : {cv::Vec3d(40, 40, 200), cv::Vec3d(40, 170, 40), cv::Vec3d(200, 60, 40),
                                cv::Vec3d(40, 200, 210), cv::Vec3d(170, 40, 140)}) {
    for (const double share : {1.0, 0.7, 0.45, 0.3}) {
      EXPECT_FALSE(model.IsBackground(LabOf(share * token))) << token << " at " << share;
    }
  }
  // Without the setting, a shadow is foreground.
  BackgroundColoursConfig blind;
  blind.shadows_are_background = false;
  BackgroundColours plain(blind);
  plain.Learn(PatchedLab(table_lab, {100, 180, 170}, 16, 24, 2.0, rng));
  EXPECT_FALSE(plain.IsBackground(LabOf(0.45 * table)));
}

TEST(BackgroundColoursTest, RejectsBadUse) {
  BackgroundColours model;
  cv::Mat foreground;
  const cv::Mat lab(48, 64, CV_8UC3, cv::Scalar(100, 128, 128));
  EXPECT_THROW(model.Segment(lab, foreground), std::logic_error);
  EXPECT_THROW(model.Learn(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(model.Learn(cv::Mat(48, 64, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(model.Learn(cv::Mat(48, 64, CV_32FC3, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(model.Learn(cv::Mat(2, 64, CV_8UC3, cv::Scalar(0))), std::invalid_argument);
  model.Learn(lab);
  ASSERT_TRUE(model.trained());
  EXPECT_THROW(model.Segment(cv::Mat(), foreground), std::invalid_argument);
  EXPECT_THROW(model.Segment(cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)), foreground), std::invalid_argument);
  // Colours do not depend on where they are: any frame size segments.
  model.Segment(cv::Mat(24, 32, CV_8UC3, cv::Scalar(100, 128, 128)), foreground);
  EXPECT_EQ(foreground.size(), cv::Size(32, 24));
  EXPECT_EQ(cv::countNonZero(foreground), 0);
  EXPECT_THROW(BackgroundColours(BackgroundColoursConfig{.stride = 0}), std::invalid_argument);
  EXPECT_THROW(BackgroundColours(BackgroundColoursConfig{.min_fraction = 0.0}), std::invalid_argument);
}

//! What the segmentation of one plant frame got right and wrong, against the renderer's ids.
struct Truth {
  int tokens = 0;              //!< tokens with ≥ 200 px in view, none of them at the border
  double worst_token = 1.0;    //!< the smallest share of such a token's pixels in the foreground
  int surface_pixels = 0;      //!< table, floor and backdrop pixels
  int false_positives = 0;     //!< of those, foreground
  int floor_pixels = 0;        //!< floor and backdrop pixels
  int floor_false = 0;         //!< of those, foreground
};

//! Segments the camera's frame of `plant` now and counts, per true primitive, what is foreground.
Truth Check(const BackgroundColours& model, const Plant& plant, HeadCamera& camera) {
  const cv::Mat lab = ToLab(camera.Capture(plant, 0).image);
  cv::Mat foreground;
  model.Segment(lab, foreground);
  const auto rendering = render::RenderWithIds(TrueDrawing(plant), {camera.intrinsics(), testing::TrueCamera(plant)});
  EXPECT_TRUE(rendering.has_value());
  if (!rendering) return {};
  const cv::Mat& ids = rendering->ids;
  // TrueDrawing lists the table, then the objects in order, then the arm and the user.
  const int objects = static_cast<int>(PlantTruth(plant).object_count());
  std::vector<int> pixels(objects, 0), found(objects, 0);
  std::vector<bool> at_border(objects, false);
  Truth t;
  for (int r = 0; r < ids.rows; ++r) {
    for (int c = 0; c < ids.cols; ++c) {
      const std::int32_t id = ids.at<std::int32_t>(r, c);
      const bool fg = foreground.at<std::uint8_t>(r, c) != 0;
      if (id == 0 || id == render::kFloorId || id == render::kNoPrimitive) {
        ++t.surface_pixels;
        t.false_positives += fg;
        if (id != 0) {
          ++t.floor_pixels;
          t.floor_false += fg;
        }
      } else if (id >= 1 && id <= objects) {
        ++pixels[id - 1];
        found[id - 1] += fg;
        if (r == 0 || c == 0 || r == ids.rows - 1 || c == ids.cols - 1) at_border[id - 1] = true;
      }
    }
  }
  for (int i = 0; i < objects; ++i) {
    if (pixels[i] < 200 || at_border[i]) continue;
    ++t.tokens;
    t.worst_token = std::min(t.worst_token, static_cast<double>(found[i]) / pixels[i]);
  }
  return t;
}

class BackgroundColoursCrowdTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(BackgroundColoursCrowdTest, LearnedWithTheTokensInViewItFindsThemAndNotTheTable) {
  auto scenario = MakeTabletopScenario("crowd", GetParam());
  ASSERT_NE(scenario, nullptr);
  const BackgroundColours model = testing::FirstFrameBackground(scenario->plant());
  ASSERT_TRUE(model.trained());
  HeadCamera camera({}, scenario->plant().config().arm, GetParam());
  const Truth first = Check(model, scenario->plant(), camera);
  scenario->RunUntil(3.0);
  const Truth settled = Check(model, scenario->plant(), camera);
  const cv::Matx33d& table = model.gaussians()[0].covariance;
  std::printf("crowd seed %llu: %zu Gaussians (table sd %.1f %.1f %.1f); first frame %d tokens, worst %.3f, %d/%d false; settled %d tokens, "
              "worst %.3f, %d/%d false\n",
              static_cast<unsigned long long>(GetParam()), model.gaussians().size(), std::sqrt(table(0, 0)),
              std::sqrt(table(1, 1)), std::sqrt(table(2, 2)), first.tokens, first.worst_token,
              first.false_positives, first.surface_pixels, settled.tokens, settled.worst_token,
              settled.false_positives, settled.surface_pixels);
  for (const Truth& t : {first, settled}) {
    EXPECT_GE(t.tokens, 8);
    EXPECT_GT(t.worst_token, 0.95) << "most of every token's pixels are foreground";
    // The χ² bound lets about one noise pixel a frame through; the lookup's cells a few more.
    EXPECT_LT(t.false_positives, 20) << "of " << t.surface_pixels << " table, floor and backdrop pixels";
  }
  RecordProperty("false_positives", settled.false_positives);
}

INSTANTIATE_TEST_SUITE_P(Seeds, BackgroundColoursCrowdTest, ::testing::Values(7u, 11u, 23u));

//! How far to the robot's left (+) or right (-) the camera is: W y, m. A look from above
//! moves the camera over the point rather than turning its gaze.
double CameraLeftward(const Plant& plant) { return testing::TrueCamera(plant).translation().y(); }

//! The steps of look_around (seed 5) at which the head is farthest left and right.
std::pair<std::int64_t, std::int64_t> ExtremeLooks() {
  auto scenario = MakeTabletopScenario("look_around", 5);
  double left = 0.0, right = 0.0;
  std::pair<std::int64_t, std::int64_t> steps{0, 0};
  for (; scenario->seconds() < 10.0; scenario->Step()) {
    const double at = CameraLeftward(scenario->plant());
    if (at > left) left = at, steps.first = scenario->step_count();
    if (at < right) right = at, steps.second = scenario->step_count();
  }
  EXPECT_GT(left, 0.3) << "the look moves the head well away from the start";
  EXPECT_LT(right, -0.3);
  return steps;
}

void RunTo(TabletopScenario& scenario, std::int64_t step) {
  while (scenario.step_count() < step) scenario.Step();
}

void Print(const char* what, const Truth& t) {
  std::printf("look_around %s: %d tokens, worst %.3f, %d/%d false (%d/%d of them floor and backdrop)\n", what,
              t.tokens, t.worst_token, t.false_positives, t.surface_pixels, t.floor_false, t.floor_pixels);
}

// The start pose looks down at the table only: no floor or backdrop is in the first frame, so
// no colour model learned from it can know them. The table's Gaussian holds at every pose; the
// floor's is learned at the first look that shows it, and from then on holds everywhere.
TEST(BackgroundColoursTest, LearnedAtOneHeadPoseItHoldsAtOthers) {
  const auto [left_step, right_step] = ExtremeLooks();
  auto scenario = MakeTabletopScenario("look_around", 5);
  const Plant& plant = scenario->plant();
  HeadCamera camera({}, plant.config().arm, 5);
  const BackgroundColours from_start = testing::FirstFrameBackground(plant);
  EXPECT_EQ(from_start.gaussians().size(), 1u) << "the table alone";
  const Truth start = Check(from_start, plant, camera);
  RunTo(*scenario, left_step);
  const BackgroundColours from_left = testing::FirstFrameBackground(plant);
  const Truth left_by_start = Check(from_start, plant, camera), left = Check(from_left, plant, camera);
  RunTo(*scenario, right_step);
  const Truth right_by_start = Check(from_start, plant, camera), right = Check(from_left, plant, camera);
  scenario->RunUntil(18.0);  // back over the start point
  const Truth back = Check(from_left, plant, camera);
  std::printf("look_around: %zu Gaussians learned at the start, %zu at the left look\n", from_start.gaussians().size(),
              from_left.gaussians().size());
  Print("start, learned there", start);
  Print("left, learned at the start", left_by_start);
  Print("right, learned at the start", right_by_start);
  Print("left, learned there", left);
  Print("right, learned at the left", right);
  Print("back at the start, learned at the left", back);
  for (const Truth* t : {&left_by_start, &right_by_start}) {
    EXPECT_LT(t->false_positives - t->floor_false, 20) << "the table's Gaussian holds at other poses";
  }
  for (const auto& [what, t] : {std::pair("left", left), std::pair("right", right), std::pair("back", back)}) {
    EXPECT_GE(t.tokens, 1) << what;
    EXPECT_GT(t.worst_token, 0.95) << what;
    // "Equally well": no worse than at the pose it was learned at, but for a few noise pixels.
    EXPECT_LE(t.false_positives, left.false_positives + 10) << what << " of " << t.surface_pixels;
    EXPECT_LT(t.false_positives, 20) << what;
  }
  EXPECT_GT(right.floor_pixels, 20000) << "the right look shows the floor, a tenth of the frame";
}

TEST(BackgroundColoursTest, TheSameFramesGiveBitIdenticalModels) {
  auto scenario = MakeTabletopScenario("crowd", 7);
  HeadCamera camera({}, scenario->plant().config().arm, 3);
  const cv::Mat first = ToLab(camera.Capture(scenario->plant(), 0).image);
  scenario->RunUntil(1.0);
  const cv::Mat second = ToLab(camera.Capture(scenario->plant(), 0).image);
  BackgroundColours a, b;
  for (BackgroundColours* m : {&a, &b}) {
    cv::setRNGSeed(m == &a ? 1 : 12345);  // OpenCV's global generator must not matter
    m->Learn(first);
    m->Learn(second);
  }
  ASSERT_EQ(a.gaussians().size(), b.gaussians().size());
  for (std::size_t i = 0; i < a.gaussians().size(); ++i) {
    const BackgroundGaussian &ga = a.gaussians()[i], &gb = b.gaussians()[i];
    EXPECT_EQ(std::memcmp(ga.mean.val, gb.mean.val, sizeof ga.mean.val), 0) << i;
    EXPECT_EQ(std::memcmp(ga.covariance.val, gb.covariance.val, sizeof ga.covariance.val), 0) << i;
    EXPECT_EQ(ga.fraction, gb.fraction) << i;
  }
  EXPECT_EQ(a.lookup(), b.lookup());
}

}  // namespace
}  // namespace simrip::sensing
