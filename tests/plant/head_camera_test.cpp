// SimRip — tests of the head camera: what it sees of the true scene, its rate, its noise.
#include "plant/head_camera.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"

namespace simrip {
namespace {

JointVector LookingDown() {
  JointVector q;
  q << 0.0, 0.9, 0.0, 0.8, 0.0, 0.9, 0.0;
  return q;
}

//! A plant with the arm at LookingDown and a red ball 0.4 m along the camera's optical axis.
struct BallInView {
  PlantConfig config;
  std::unique_ptr<Plant> plant;
  Eigen::Vector3d ball_W;
  explicit BallInView(const PlantConfig& base = {}) : config(base) {
    config.initial_angles = LookingDown();
    plant = std::make_unique<Plant>(config);
    const ArmFrames frames = ForwardKinematics(config.arm, LookingDown());
    ball_W = frames.X_WC * Eigen::Vector3d(0.0, 0.0, 0.4);
    PlantObjectSpec ball;
    ball.shape = PlantShape::kBall;
    ball.size = Eigen::Vector3d::Constant(0.06);
    ball.colour = {"red", {230, 20, 20}};
    ball.position = ball_W;
    plant->AddObject(ball);
  }
};

HeadCameraConfig Small(double noise) {
  HeadCameraConfig config;
  config.width = 160;
  config.height = 120;
  config.noise_sigma = noise;
  return config;
}

TEST(HeadCameraTest, SeesTheBallWhereThePinholeModelPutsIt) {
  BallInView scene;
  HeadCamera camera(Small(0.0), scene.config.arm, 1);
  const CameraFrame frame = camera.Capture(*scene.plant, 0);
  ASSERT_EQ(frame.image.type(), CV_8UC3);
  ASSERT_EQ(frame.image.cols, 160);
  // The ball is on the optical axis: the image centre is red (BGR), its corners are not.
  const cv::Vec3b centre = frame.image.at<cv::Vec3b>(60, 80);
  EXPECT_GT(centre[2], 2 * centre[1]);
  EXPECT_GT(centre[2], 2 * centre[0]);
  const cv::Vec3b corner = frame.image.at<cv::Vec3b>(0, 0);
  EXPECT_LT(corner[2], 2 * corner[1] + 10);
}

TEST(HeadCameraTest, FramesComeAtTheConfiguredRate) {
  BallInView scene;
  HeadCamera camera(Small(0.0), scene.config.arm, 1);  // 100 ms = 20 control ticks
  EXPECT_TRUE(camera.Due(0));
  EXPECT_FALSE(camera.Due(19));
  EXPECT_TRUE(camera.Due(20));
  EXPECT_DOUBLE_EQ(camera.Capture(*scene.plant, 40).t, 0.2);
}

TEST(HeadCameraTest, NoiseIsSeededAndOfTheConfiguredSize) {
  BallInView scene;
  HeadCamera clean(Small(0.0), scene.config.arm, 1);
  HeadCamera noisy(Small(5.0), scene.config.arm, 7);
  HeadCamera again(Small(5.0), scene.config.arm, 7);
  const cv::Mat truth = clean.Capture(*scene.plant, 0).image;
  const cv::Mat a = noisy.Capture(*scene.plant, 0).image;
  const cv::Mat b = again.Capture(*scene.plant, 0).image;
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);  // same seed, same noise
  cv::Mat difference;
  cv::Mat(a).convertTo(difference, CV_64FC3);
  cv::Mat base;
  truth.convertTo(base, CV_64FC3);
  difference -= base;
  cv::Scalar mean, deviation;
  cv::meanStdDev(difference.reshape(1), mean, deviation);
  EXPECT_NEAR(mean[0], 0.0, 0.3);
  EXPECT_NEAR(deviation[0], 5.0, 0.5);
  EXPECT_NE(cv::norm(a, noisy.Capture(*scene.plant, 20).image, cv::NORM_INF), 0.0);  // fresh noise per frame
}

TEST(HeadCameraTest, ImpossibleSettingsAreRefused) {
  const ArmModel arm = ArmModel::Ripley();
  HeadCameraConfig fast = Small(0.0);
  fast.frame_period = std::chrono::milliseconds(1);
  EXPECT_THROW(HeadCamera(fast, arm, 1), std::invalid_argument);
  HeadCameraConfig empty = Small(0.0);
  empty.width = 0;
  EXPECT_THROW(HeadCamera(empty, arm, 1), std::invalid_argument);
}

TEST(HeadCameraTest, NoiseIsGaussianIndependentAndDeterministicAtFullSize) {
  BallInView scene;
  HeadCameraConfig config;  // 640x480, sigma 3, as the tabletop runs it
  HeadCamera clean([&] { auto c = config; c.noise_sigma = 0.0; return c; }(), scene.config.arm, 1);
  HeadCamera noisy(config, scene.config.arm, 3), again(config, scene.config.arm, 3), other(config, scene.config.arm, 4);
  const cv::Mat truth = clean.Capture(*scene.plant, 0).image;
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(noisy.Capture(*scene.plant, 20 * i).image);
    EXPECT_EQ(cv::norm(frames.back(), again.Capture(*scene.plant, 20 * i).image, cv::NORM_INF), 0.0);
  }
  EXPECT_NE(cv::norm(frames[0], other.Capture(*scene.plant, 0).image, cv::NORM_INF), 0.0);
  // Noise where no channel can saturate (3 sigma of 8 off either end).
  std::vector<cv::Mat> noise;
  for (const cv::Mat& f : frames) {
    cv::Mat n;
    cv::subtract(f, truth, n, cv::noArray(), CV_32FC3);
    noise.push_back(n.reshape(1));
  }
  const cv::Mat flat = truth.reshape(1);
  const cv::Mat usable = (flat > 24) & (flat < 231);
  ASSERT_GT(cv::countNonZero(usable), static_cast<int>(flat.total() * 9 / 10));
  for (const cv::Mat& n : noise) {
    cv::Scalar mean, sd;
    cv::meanStdDev(n, mean, sd, usable);
    EXPECT_NEAR(mean[0], 0.0, 0.05);
    EXPECT_NEAR(sd[0], std::sqrt(9.0 + 1.0 / 12.0), 0.05);  // sigma, and rounding to whole levels
    // Gaussian tails: |rounded sample| >= 7 and >= 10 as often as |N(0, 3²)| > 6.5 and > 9.5.
    const cv::Mat a = cv::abs(n);
    const double n_usable = cv::countNonZero(usable);
    EXPECT_NEAR(cv::countNonZero((a > 6.5) & usable) / n_usable, 0.03026, 0.002);
    EXPECT_NEAR(cv::countNonZero((a > 9.5) & usable) / n_usable, 0.00154, 0.0004);
  }
  // No correlation between neighbouring channels and pixels, nor between frames.
  const auto correlation = [&](const cv::Mat& x, const cv::Mat& y, const cv::Mat& mask) {
    cv::Mat product = x.mul(y);
    return cv::mean(product, mask)[0] / 9.0;
  };
  const cv::Rect left(0, 0, noise[0].cols - 3, noise[0].rows), right(3, 0, noise[0].cols - 3, noise[0].rows);
  EXPECT_NEAR(correlation(noise[0](left), noise[0](right), usable(left) & usable(right)), 0.0, 0.01);
  const cv::Rect one(0, 0, noise[0].cols - 1, noise[0].rows), next(1, 0, noise[0].cols - 1, noise[0].rows);
  EXPECT_NEAR(correlation(noise[0](one), noise[0](next), usable(one) & usable(next)), 0.0, 0.01);
  EXPECT_NEAR(correlation(noise[0], noise[1], usable), 0.0, 0.01);
  EXPECT_NEAR(correlation(noise[1], noise[2], usable), 0.0, 0.01);
}

TEST(HeadCameraTest, FramesAreTheSameBitsOnAnyNumberOfThreads) {
  BallInView scene;
  HeadCameraConfig config;
  HeadCamera one(config, scene.config.arm, 5);
  config.threads = 2;
  HeadCamera two(config, scene.config.arm, 5);
  config.threads = 3;
  HeadCamera three(config, scene.config.arm, 5);
  for (int i = 0; i < 3; ++i) {
    const cv::Mat a = one.Capture(*scene.plant, 20 * i).image;
    EXPECT_EQ(cv::norm(a, two.Capture(*scene.plant, 20 * i).image, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a, three.Capture(*scene.plant, 20 * i).image, cv::NORM_INF), 0.0);
  }
}

TEST(HeadCameraTest, WithoutNoiseTheFrameIsTheRendering) {
  BallInView scene;
  HeadCamera clean(Small(0.0), scene.config.arm, 9);
  const cv::Mat a = clean.Capture(*scene.plant, 0).image;
  const cv::Mat b = clean.Capture(*scene.plant, 20).image;
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(HeadCameraTest, ExposureAndWhiteBalanceDriftSlowlyAndAsTheSeedSays) {
  PlantConfig drifting;
  drifting.camera_drift = CameraDrift{.exposure = 0.2, .white_balance = 0.1, .period = 4.0};
  BallInView still, drifted(drifting);
  HeadCamera fixed(Small(0.0), still.config.arm, 5), camera(Small(0.0), drifted.config.arm, 5),
      twin(Small(0.0), drifted.config.arm, 5), other(Small(0.0), drifted.config.arm, 6);
  const cv::Scalar plain = cv::mean(fixed.Capture(*still.plant, 0).image);
  double lowest = 2.0, highest = 0.0;
  for (std::int64_t tick = 0; tick <= 800; tick += 20) {  // 4 s: one exposure period
    const cv::Mat frame = camera.Capture(*drifted.plant, tick).image;
    EXPECT_EQ(cv::norm(frame, twin.Capture(*drifted.plant, tick).image, cv::NORM_INF), 0.0) << "the same seed";
    const cv::Scalar means = cv::mean(frame);
    for (int k = 0; k < 3; ++k) {
      const double gain = means[k] / plain[k];
      EXPECT_GE(gain, 0.8 * 0.9 - 0.01);
      EXPECT_LE(gain, 1.2 * 1.1 + 0.01);
      lowest = std::min(lowest, gain);
      highest = std::max(highest, gain);
    }
  }
  EXPECT_GT(highest - lowest, 0.3) << "over a period the exposure swings by most of ±20%";
  EXPECT_GT(cv::norm(camera.Capture(*drifted.plant, 100).image, other.Capture(*drifted.plant, 100).image, cv::NORM_INF), 0.0)
      << "another seed, another phase";
}

TEST(HeadCameraTest, ALightChangeShowsFromItsTimeOn) {
  PlantConfig changing;
  render::Light dim = changing.light;
  dim.ambient = 0.1;
  dim.tint = {0.5, 0.5, 0.5};
  changing.light_changes = {{0.05, dim}};
  BallInView scene(changing);
  EXPECT_EQ(LightAt(scene.config, 0.0), scene.config.light);
  EXPECT_EQ(LightAt(scene.config, 0.05), dim);
  HeadCamera camera(Small(0.0), scene.config.arm, 1);
  const double before = cv::mean(camera.Capture(*scene.plant, 0).image)[2];
  for (int i = 0; i < 10; ++i) scene.plant->Step(ActuatorCommand{});  // 50 ms
  const double after = cv::mean(camera.Capture(*scene.plant, 10).image)[2];
  EXPECT_LT(after, 0.6 * before);
}

}  // namespace
}  // namespace simrip
