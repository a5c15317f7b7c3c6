// SimRip tests — ExposureTracker: a frame whose channels a camera's exposure or white balance
// scaled is brought back to the colours the background was learned in, from the table's pixels
// alone, as the gains creep; a jump too large to follow and frames it cannot judge leave the
// gains as they were.
#include "sensing/exposure.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sensing/lab.hpp"

namespace simrip::sensing {
namespace {

//! A wooden table (BGR) with noise and a dozen blue and red tokens on it.
cv::Mat Tabletop(cv::RNG& rng) {
  cv::Mat frame(240, 320, CV_16SC3, cv::Scalar(105, 140, 170));
  for (int i = 0; i < 12; ++i) {
    const cv::Rect token(12 + (i % 6) * 50, 30 + (i / 6) * 110, 24, 24);
    frame(token).setTo(i % 2 == 0 ? cv::Scalar(200, 60, 40) : cv::Scalar(40, 40, 200));
  }
  cv::Mat noise(frame.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(3.0));
  frame += noise;
  cv::Mat bgr;
  frame.convertTo(bgr, CV_8UC3);
  return bgr;
}

cv::Mat Scaled(const cv::Mat& bgr, const cv::Vec3d& gains) {
  cv::Mat out;
  cv::multiply(bgr, cv::Scalar(gains[0], gains[1], gains[2]), out);
  return out;
}

BackgroundColours LearnedOn(const cv::Mat& bgr) {
  BackgroundColours background;
  background.Learn(ToLab(bgr));
  return background;
}

TEST(ExposureTest, AFrameScaledChannelByChannelIsBroughtBackToTheLearnedColours) {
  cv::RNG rng(1);
  const cv::Mat first = Tabletop(rng);
  const BackgroundColours background = LearnedOn(first);
  ExposureTracker tracker;
  // The gains creep over frames, as an exposure and a white balance drift.
  for (int i = 1; i <= 20; ++i) {
    const cv::Vec3d gains(1.0 - 0.01 * i, 1.0 + 0.005 * i, 1.0 + 0.012 * i);
    const cv::Mat corrected = tracker.Correct(Scaled(Tabletop(rng), gains), background).clone();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(tracker.gains()[k], gains[k], 0.012) << "frame " << i << " channel " << k;
    // The table looks as it did; so do the tokens, in their colours.
    const cv::Scalar then = cv::mean(first(cv::Rect(0, 0, 320, 20))), now = cv::mean(corrected(cv::Rect(0, 0, 320, 20)));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(now[k], then[k], 1.5) << "frame " << i;
    EXPECT_NEAR(corrected.at<cv::Vec3b>(42, 24)[0], 200, 6);
  }
}

TEST(ExposureTest, AJumpTooLargeToFollowLeavesTheGainsAsTheyWere) {
  cv::RNG rng(2);
  const BackgroundColours background = LearnedOn(Tabletop(rng));
  ExposureTracker tracker;
  tracker.Correct(Scaled(Tabletop(rng), {0.97, 1.0, 1.02}), background);
  const cv::Vec3d before = tracker.gains();
  // A lamp switched on: every channel 40% up at once, the blue 50%.
  tracker.Correct(Scaled(Tabletop(rng), {1.5, 1.4, 1.4}), background);
  EXPECT_EQ(tracker.gains(), before);
}

TEST(ExposureTest, FramesItCannotJudgePassAsTheyAre) {
  cv::RNG rng(3);
  const cv::Mat frame = Tabletop(rng);
  ExposureTracker tracker;
  // Before the background is learned.
  EXPECT_EQ(tracker.Correct(frame, BackgroundColours()).data, frame.data);
  const BackgroundColours background = LearnedOn(frame);
  // Unchanged gains: the frame itself, no copy.
  const cv::Mat same = Tabletop(rng);
  EXPECT_EQ(tracker.Correct(same, background).data, same.data);
  // A view with no table in it (the floor, grey) keeps the last gains.
  tracker.Correct(Scaled(Tabletop(rng), {0.9, 1.0, 1.0}), background);
  const cv::Vec3d before = tracker.gains();
  const cv::Mat floor(240, 320, CV_8UC3, cv::Scalar(80, 85, 90));
  tracker.Correct(floor, background);
  EXPECT_EQ(tracker.gains(), before);
}

TEST(ExposureTest, BadInputIsRefused) {
  EXPECT_THROW(ExposureTracker(ExposureConfig{.stride = 0}), std::invalid_argument);
  EXPECT_THROW(ExposureTracker(ExposureConfig{.min_table_share = 0.0}), std::invalid_argument);
  ExposureTracker tracker;
  EXPECT_THROW(tracker.Correct(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), BackgroundColours()), std::invalid_argument);
}

}  // namespace
}  // namespace simrip::sensing
