// SimRip — the per-pixel Gaussian background: learning, the Mahalanobis threshold, updates.
#include "sensing/background_model.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

//! A uniform Lab frame with Gaussian noise of `sd` per channel.
cv::Mat NoisyLab(cv::Vec3b colour, double sd, cv::RNG& rng) {
  cv::Mat noise(48, 64, CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sd));
  cv::Mat frame(48, 64, CV_16SC3, cv::Scalar(colour[0], colour[1], colour[2]));
  frame += noise;
  cv::Mat lab;
  frame.convertTo(lab, CV_8UC3);
  return lab;
}

TEST(BackgroundModelTest, LearnsMeanAndVarianceOfItsFrames) {
  cv::RNG rng(1);
  BackgroundModel model;
  for (int i = 0; i < 200; ++i) model.Learn(NoisyLab({120, 130, 140}, 3.0, rng));
  const cv::Scalar mean = cv::mean(model.mean()), variance = cv::mean(model.variance());
  EXPECT_NEAR(mean[0], 120.0, 0.1);
  EXPECT_NEAR(mean[2], 140.0, 0.1);
  EXPECT_NEAR(variance[1], 9.0, 0.6);  // sd 3, plus the rounding to integers (1/12)
}

TEST(BackgroundModelTest, NoiseIsBackgroundAndAnObjectIsForeground) {
  cv::RNG rng(2);
  BackgroundModel model;
  for (int i = 0; i < 20; ++i) model.Learn(NoisyLab({120, 130, 140}, 3.0, rng));
  cv::Mat frame = NoisyLab({120, 130, 140}, 3.0, rng), mask;
  model.Segment(frame, mask);
  EXPECT_LE(cv::countNonZero(mask), 3) << "noise should almost never cross the threshold";
  // A patch only 8 units off in b (≈ 2.7 sd, squared distance ≈ 7) stays background; 25 off is found.
  cv::rectangle(frame, cv::Rect(5, 5, 10, 10), cv::Scalar(120, 130, 148), cv::FILLED);
  cv::rectangle(frame, cv::Rect(30, 20, 10, 10), cv::Scalar(120, 130, 165), cv::FILLED);
  model.Segment(frame, mask);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(5, 5, 10, 10))), 0);
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(30, 20, 10, 10))), 100);
}

TEST(BackgroundModelTest, UpdatesFollowTheTableButNotTheObjects) {
  cv::RNG rng(3);
  BackgroundModel model;
  for (int i = 0; i < 20; ++i) model.Learn(NoisyLab({120, 130, 140}, 3.0, rng));
  const cv::Mat brighter = NoisyLab({126, 130, 140}, 3.0, rng);
  cv::Mat mask = cv::Mat::zeros(brighter.size(), CV_8UC1);
  mask(cv::Rect(0, 0, 10, 10)).setTo(255);
  for (int i = 0; i < 100; ++i) model.Update(brighter, mask);
  // One frame shown 100 times: each pixel's mean converges to that frame's noisy value.
  EXPECT_NEAR(cv::mean(model.mean()(cv::Rect(20, 20, 40, 25)))[0], 126.0, 0.3) << "the table drifts with the light";
  EXPECT_NEAR(cv::mean(model.mean()(cv::Rect(0, 0, 10, 10)))[0], 120.0, 0.3) << "masked pixels keep their model";
}

TEST(BackgroundModelTest, RejectsBadUse) {
  BackgroundModel model;
  cv::Mat mask;
  EXPECT_THROW(model.Segment(cv::Mat(4, 4, CV_8UC3), mask), std::logic_error);
  EXPECT_THROW(model.Learn(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
  model.Learn(cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(100)));
  EXPECT_THROW(model.Learn(cv::Mat(5, 4, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(BackgroundModel(BackgroundConfig{.learning_rate = 0.0f}), std::invalid_argument);
}

}  // namespace
}  // namespace simrip::sensing
