// SimRip — the skin-colour head detector: the surface the head is projected onto, the skin
// model under shading, drawn skin discs and boxes, and head-camera frames of the plant's user
// checked against plant truth.
#include "sensing/user_head.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "plant/head_camera.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"
#include "sensing/lab.hpp"
#include "tests/plant/camera_truth.hpp"

namespace simrip::sensing {
namespace {

constexpr std::array<std::uint8_t, 3> kSkin{224, 172, 138};   // plant/true_drawing.cpp's user
constexpr std::array<std::uint8_t, 3> kTable{170, 140, 105};  // and its table top
constexpr std::array<std::uint8_t, 3> kBackdrop{60, 64, 72};

cv::Vec3d LabOf(const std::array<std::uint8_t, 3>& rgb, double intensity) {
  const auto channel = [intensity](std::uint8_t c) { return cv::saturate_cast<std::uint8_t>(c * intensity); };
  cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(channel(rgb[2]), channel(rgb[1]), channel(rgb[0])));
  const cv::Vec3b lab = ToLab(bgr).at<cv::Vec3b>(0, 0);
  return {static_cast<double>(lab[0]), static_cast<double>(lab[1]), static_cast<double>(lab[2])};
}

TEST(UserHeadTest, TheDefaultCylinderHoldsEveryFarSideSeat) {
  const HeadSurface surface;
  const Eigen::Vector3d eye(-0.38, 0.0, 0.865);
  for (const double y : {-0.5, -0.3, 0.0, 0.4}) {
    const Eigen::Vector3d seat(0.75, y, 0.35);
    const auto hit = RayOnSurface(surface, eye, 2.0 * (seat - eye));  // the direction's scale is free
    ASSERT_TRUE(hit.has_value()) << y;
    EXPECT_LT((*hit - seat).norm(), 1e-9) << y;
  }
  EXPECT_FALSE(RayOnSurface(surface, eye, Eigen::Vector3d::UnitY()).has_value()) << "along the axis";
}

TEST(UserHeadTest, ASphereGivesTheFartherCrossingAheadOfTheEye) {
  const HeadSurface sphere{Eigen::Vector3d(0.0, 0.0, 0.35), Eigen::Vector3d::Zero(), 0.75};
  // From inside, the only crossing ahead.
  const auto inside = RayOnSurface(sphere, Eigen::Vector3d(-0.4, 0.0, 0.35), Eigen::Vector3d(1.0, 0.0, 0.0));
  ASSERT_TRUE(inside.has_value());
  EXPECT_LT((*inside - Eigen::Vector3d(0.75, 0.0, 0.35)).norm(), 1e-9);
  // From outside, through the sphere: the far side, where a user across the table sits.
  const auto outside = RayOnSurface(sphere, Eigen::Vector3d(-2.0, 0.0, 0.35), Eigen::Vector3d(1.0, 0.0, 0.0));
  ASSERT_TRUE(outside.has_value());
  EXPECT_NEAR(outside->x(), 0.75, 1e-9);
  EXPECT_FALSE(RayOnSurface(sphere, Eigen::Vector3d(-2.0, 0.0, 0.35), Eigen::Vector3d(-1.0, 0.0, 0.0)).has_value())
      << "the sphere is behind the eye";
  EXPECT_FALSE(RayOnSurface(sphere, Eigen::Vector3d(-2.0, 0.0, 0.35), Eigen::Vector3d(0.0, 0.0, 1.0)).has_value())
      << "the ray passes beside it";
}

TEST(UserHeadTest, SkinStaysSkinUnderAllShadingAndTheSceneDoesNot) {
  const SkinModel skin = DefaultSkinModel();
  const double threshold = UserHeadConfig{}.max_distance_squared;
  for (double intensity = 0.35; intensity <= 1.0; intensity += 0.05) {
    EXPECT_LT(skin.DistanceSquared(LabOf(kSkin, intensity)), threshold) << intensity;
  }
  // The lit table top (0.93 under the plant's light), the closest colour in the scene.
  EXPECT_GT(skin.DistanceSquared(LabOf(kTable, 0.93)), 2.0 * threshold);
  for (const std::array<std::uint8_t, 3> other : {kBackdrop, std::array<std::uint8_t, 3>{90, 85, 80},
                                                  std::array<std::uint8_t, 3>{150, 150, 158},
                                                  std::array<std::uint8_t, 3>{200, 30, 30},
                                                  std::array<std::uint8_t, 3>{230, 210, 40}}) {
    for (const double intensity : {0.5, 0.93}) {
      EXPECT_GT(skin.DistanceSquared(LabOf(other, intensity)), threshold)
          << int(other[0]) << "," << int(other[1]) << "," << int(other[2]) << " at " << intensity;
    }
  }
  EXPECT_THROW(FitSkinModel({cv::Vec3d(1, 2, 3)}, 1.0), std::invalid_argument);
  EXPECT_THROW(ShadedColourModel(kSkin, 1.0, 1.0), std::invalid_argument);
}

//! A camera where the plant's head camera stands when it looks at the middle seat, over a
//! noisy backdrop into which tests draw skin.
struct Drawing {
  render::Intrinsics k = render::IntrinsicsFromHorizontalFov(640, 480, 1.0);
  Eigen::Isometry3d X_WC = *render::LookAt({-0.38, 0.0, 0.865}, {0.75, 0.0, 0.35});
  cv::Mat bgr{480, 640, CV_8UC3, cv::Scalar(kBackdrop[2], kBackdrop[1], kBackdrop[0])};

  Eigen::Vector2d Pixel(const Eigen::Vector3d& p_W) const { return *render::Project({k, X_WC}, p_W); }
  double PixelsAcross(const Eigen::Vector3d& p_W, double metres) const {
    return k.fx * metres / (X_WC.inverse() * p_W).z();
  }
  //! Skin shaded from fully lit at the top to the plant's ambient 0.35 at the bottom.
  void Shade(const cv::Mat& mask) {
    const cv::Rect box = cv::boundingRect(mask);
    for (int r = box.y; r < box.y + box.height; ++r) {
      const double intensity = 1.0 - 0.65 * (r - box.y) / std::max(1, box.height - 1);
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (!mask.at<std::uint8_t>(r, c)) continue;
        bgr.at<cv::Vec3b>(r, c) = {cv::saturate_cast<std::uint8_t>(kSkin[2] * intensity),
                                   cv::saturate_cast<std::uint8_t>(kSkin[1] * intensity),
                                   cv::saturate_cast<std::uint8_t>(kSkin[0] * intensity)};
      }
    }
  }
  void Disc(const Eigen::Vector3d& centre_W, double radius) {
    const Eigen::Vector2d uv = Pixel(centre_W);
    cv::Mat mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
    cv::circle(mask, cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y()))),
               static_cast<int>(std::lround(PixelsAcross(centre_W, radius))), 255, cv::FILLED);
    Shade(mask);
  }
  void Box(const Eigen::Vector3d& centre_W, double width, double height) {
    const Eigen::Vector2d uv = Pixel(centre_W);
    const double w = PixelsAcross(centre_W, width), h = PixelsAcross(centre_W, height);
    cv::Mat mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
    cv::rectangle(mask, cv::Rect(static_cast<int>(uv.x() - w / 2), static_cast<int>(uv.y() - h / 2),
                                 static_cast<int>(w), static_cast<int>(h)), 255, cv::FILLED);
    Shade(mask);
  }
  cv::Mat Lab(std::uint64_t seed = 3) const {
    cv::Mat noise(bgr.size(), CV_16SC3), noisy;
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(3.0));
    bgr.convertTo(noisy, CV_16SC3);
    noisy += noise;
    cv::Mat out;
    noisy.convertTo(out, CV_8UC3);
    return ToLab(out);
  }
};

TEST(UserHeadTest, ADrawnSkinDiscIsTheHeadOnTheSurface) {
  Drawing d;
  const Eigen::Vector3d head(0.75, 0.15, 0.35);
  d.Disc(head, 0.1);
  const auto found = FindUserHead(d.Lab(), d.k, d.X_WC);
  ASSERT_TRUE(found.has_value());
  // 1 px is 2 mm at this 1.2 m; the drawn disc is rounded to whole pixels.
  EXPECT_LT((found->p_W - head).norm(), 0.006);
  EXPECT_NEAR(found->diameter, 0.2, 0.01);
  EXPECT_GT(found->circle_fill, 0.9);
}

TEST(UserHeadTest, AHandShapedBoxIsSkinButNotAHead) {
  Drawing d;
  d.Box(Eigen::Vector3d(0.75, 0.1, 0.35), 0.11, 0.08);
  const cv::Mat lab = d.Lab();
  const auto candidates = SkinCandidates(lab, d.k, d.X_WC);
  ASSERT_EQ(candidates.size(), 1u) << "the box is skin";
  EXPECT_LT(candidates[0].circle_fill, UserHeadConfig{}.min_circle_fill);
  EXPECT_FALSE(FindUserHead(lab, d.k, d.X_WC).has_value());
  // With a head drawn beside it, the head is the one taken.
  const Eigen::Vector3d head(0.75, -0.25, 0.35);
  d.Disc(head, 0.1);
  const auto found = FindUserHead(d.Lab(), d.k, d.X_WC);
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((found->p_W - head).norm(), 0.006);
}

TEST(UserHeadTest, ASmallSkinDiscIsNotAHead) {
  Drawing d;
  d.Disc(Eigen::Vector3d(0.75, 0.0, 0.35), 0.05);  // a skin-coloured ball, 10 cm across
  const cv::Mat lab = d.Lab();
  const auto candidates = SkinCandidates(lab, d.k, d.X_WC);
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_NEAR(candidates[0].diameter, 0.1, 0.01);
  EXPECT_FALSE(FindUserHead(lab, d.k, d.X_WC).has_value());
}

TEST(UserHeadTest, NoSkinNoHead) {
  Drawing d;
  cv::rectangle(d.bgr, cv::Rect(0, 300, 640, 180), cv::Scalar(kTable[2], kTable[1], kTable[0]) * 0.93, cv::FILLED);
  const cv::Mat lab = d.Lab();
  // Only where the filter blends the table's edge into the backdrop: a few stray pixels.
  EXPECT_LT(cv::countNonZero(SkinMask(lab)), 60);
  EXPECT_TRUE(SkinCandidates(lab, d.k, d.X_WC).empty());
  EXPECT_FALSE(FindUserHead(lab, d.k, d.X_WC).has_value());
}

TEST(UserHeadTest, RejectsFramesOfTheWrongTypeOrSize) {
  const Drawing d;
  EXPECT_THROW(SkinMask(d.bgr.reshape(1)), std::invalid_argument);
  EXPECT_THROW(FindUserHead(d.Lab()(cv::Rect(0, 0, 320, 240)), d.k, d.X_WC), std::invalid_argument);
}

// ---- Head-camera frames of the plant: the user as the plant renders it. ----

//! Where the camera looks from across the table at the user: high over the robot's edge, as a
//! robot watching its partner holds it.
const Eigen::Vector3d kUserWatchEye(-0.37, 0.0, 0.86);

//! A plant with the user's seat at `seat_y`, the arm moved (inverse kinematics) to look at
//! `look_W` from kUserWatchEye, and one camera frame of it.
struct PlantView {
  PlantConfig config;
  std::unique_ptr<Plant> plant;
  cv::Mat lab;
  render::Intrinsics k;
  Eigen::Isometry3d X_WC;  //!< from the sensed joint angles, as the robot knows it

  PlantView(double seat_y, const Eigen::Vector3d& look_W, const Eigen::Vector3d& hand_rest, std::uint64_t seed) {
    config.user.seat_y = seat_y;
    config.user.hand_rest = hand_rest;
    const IkResult ik = SolveView(config.arm, kUserWatchEye, look_W, JointVector::Zero());
    if (!ik.ok()) throw std::runtime_error("the arm cannot look there from the watching eye");
    config.initial_angles = ik.q;
    config.seed = seed;
    plant = std::make_unique<Plant>(config);
    HeadCamera camera({}, config.arm, seed);
    lab = ToLab(camera.Capture(*plant, 0).image);
    k = camera.intrinsics();
    X_WC = ForwardKinematics(config.arm, plant->sensors().joint_angles).X_WC;
  }

  //! Whether the sphere of `radius` about p_W is wholly in the true camera's view.
  bool WhollyInView(const Eigen::Vector3d& p_W, double radius) const {
    const Eigen::Matrix3d R = testing::TrueCamera(*plant).linear();
    const Eigen::Vector3d x = R.col(0), y = R.col(1);
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(Eigen::Vector3d::Zero()), x, Eigen::Vector3d(-x), y,
                                          Eigen::Vector3d(-y)}) {
      if (!testing::InView(*plant, p_W + radius * offset)) return false;
    }
    return true;
  }
};

const Eigen::Vector3d kMiddleSeat(0.75, 0.0, 0.35);
const Eigen::Vector3d kHandRest = UserSpec{}.hand_rest;

class PlantUserHeadTest : public ::testing::TestWithParam<double> {};

TEST_P(PlantUserHeadTest, TheHeadIsFoundWithinACentimetreOfTruth) {
  const PlantView view(GetParam(), kMiddleSeat, kHandRest, 5);
  const Eigen::Vector3d truth = PlantTruth(*view.plant).user_head();
  ASSERT_TRUE(view.WhollyInView(truth, view.config.user.head_radius)) << "the pose should show the whole head";
  ASSERT_TRUE(testing::InView(*view.plant, PlantTruth(*view.plant).user_hand().translation())) << "and the hand";
  const auto found = FindUserHead(view.lab, view.k, view.X_WC);
  ASSERT_TRUE(found.has_value());
  // The issue asks 5 cm. The cylinder holds the seat line exactly, so the error is the
  // centroid's: 1 px is ≈ 2 mm at the head's 1.2–1.3 m, and the box filter moves the outline
  // by at most 2 px, unevenly only where the sphere's dark side meets the backdrop.
  const double error = (found->p_W - truth).norm();
  EXPECT_LT(error, 0.01);
  EXPECT_NEAR(found->diameter, 2.0 * view.config.user.head_radius, 0.02);
  std::printf("seat y = %+.2f: head %.1f mm from truth, %.3f m across, circle fill %.2f\n", GetParam(),
              error * 1000.0, found->diameter, found->circle_fill);
  RecordProperty("head_error_um", static_cast<int>(std::lround(error * 1e6)));

  // A sphere about the table through the middle seat holds only that seat: off it, the same
  // centroid lands short along the ray, where the ray through the true head meets the sphere.
  UserHeadConfig sphere;
  const Eigen::Vector3d centre(0.0, 0.0, kMiddleSeat.z());
  sphere.surface = {centre, Eigen::Vector3d::Zero(), kMiddleSeat.x()};
  const auto on_sphere = FindUserHead(view.lab, view.k, view.X_WC, sphere);
  ASSERT_TRUE(on_sphere.has_value());
  const Eigen::Vector3d eye = view.X_WC.translation(), ray = (truth - eye).normalized();
  // |eye + s·ray − centre| = radius; the eye is inside the sphere, so the root ahead of it.
  const double along = ray.dot(eye - centre);
  const double s = -along + std::sqrt(along * along - (eye - centre).squaredNorm() + kMiddleSeat.x() * kMiddleSeat.x());
  const Eigen::Vector3d on_the_sphere = eye + s * ray;
  if (GetParam() != 0.0) {
    EXPECT_GT((on_the_sphere - truth).norm(), 0.03) << "off the middle seat, off the sphere";
  }
  EXPECT_LT((on_sphere->p_W - on_the_sphere).norm(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Seats, PlantUserHeadTest, ::testing::Values(0.0, -0.3, -0.4));

TEST(PlantUserHeadTest, TheHandAloneIsNotTakenForTheHead) {
  // The user sits far to the robot's left, out of view; the hand rests where it does, in view.
  const PlantView view(1.5, kHandRest, kHandRest, 7);
  const PlantTruth truth(*view.plant);
  ASSERT_FALSE(testing::InView(*view.plant, truth.user_head()));
  ASSERT_TRUE(testing::InView(*view.plant, truth.user_hand().translation()));
  const UserHeadConfig config;
  const Eigen::Vector2d uv = *render::Project({view.k, view.X_WC}, truth.user_hand().translation());
  const cv::Point hand_px(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  int hands = 0;
  for (const UserHead& candidate : SkinCandidates(view.lab, view.k, view.X_WC)) {
    if (!candidate.region.box.contains(hand_px)) continue;
    ++hands;
    // Each rule on its own turns the hand away.
    EXPECT_LT(candidate.circle_fill, config.min_circle_fill);
    EXPECT_LT(candidate.diameter, config.min_diameter);
    EXPECT_LT(candidate.p_W.z(), config.min_height);
  }
  EXPECT_EQ(hands, 1) << "the hand is skin";
  EXPECT_FALSE(FindUserHead(view.lab, view.k, view.X_WC).has_value());
}

TEST(PlantUserHeadTest, NoUserInViewNoHead) {
  // The user and the hand both far to the robot's left; the camera faces the middle seat.
  const PlantView view(1.5, kMiddleSeat, Eigen::Vector3d(0.55, 1.5, 0.2), 9);
  const PlantTruth truth(*view.plant);
  ASSERT_FALSE(testing::InView(*view.plant, truth.user_head()));
  ASSERT_FALSE(testing::InView(*view.plant, truth.user_hand().translation()));
  EXPECT_TRUE(SkinCandidates(view.lab, view.k, view.X_WC).empty());
  EXPECT_FALSE(FindUserHead(view.lab, view.k, view.X_WC).has_value());
}

}  // namespace
}  // namespace simrip::sensing
