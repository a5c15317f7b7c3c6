// SimRip — the camera's exposure and white balance, tracked against the learned background. A
// camera's automatic exposure and white balance wander, and a room's light fades: the table
// then shows each channel scaled by some gain. The background's largest colour when first
// learned (the table, lit) is the reference; the gains are the medians of the frame's table
// pixels over it, channel by channel, followed from frame to frame, and the frame is divided by
// them before the vision sees it. Colours named under the light the background was learned in
// keep their names (a von Kries adaptation). A jump too large to follow (a lamp switched on)
// is not: the gains hold until the table is found again.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "sensing/background_colours.hpp"

namespace simrip::sensing {

struct ExposureConfig {
  //! Frames are sampled one pixel in stride×stride: 4800 samples of a 640x480 frame.
  int stride = 8;
  //! A sample is the table's when its squared Mahalanobis distance to the table's colour is
  //! under this, once corrected by the last gains: the background's own bound, which a drift
  //! of a few percent between two frames stays well inside.
  double gate_squared = 30.0;
  //! At least this share of the samples must be the table's for the gains to be worked out
  //! from them; with fewer (the camera turned away, or a jump the gate misses: a lamp switched
  //! on) the last gains hold.
  double min_table_share = 0.15;
  //! Frames whose gains all lie within this of 1 are passed on as they are.
  double deadband = 0.01;
};

class ExposureTracker {
 public:
  //! Throws std::invalid_argument on a configuration out of range.
  explicit ExposureTracker(const ExposureConfig& config = {});

  //! `bgr` (CV_8UC3) as the background model saw frames when it learned them: each channel
  //! divided by its gain. Before the background is learned, and while the gains stay within
  //! the deadband, `bgr` itself. The result is valid until the next call.
  const cv::Mat& Correct(const cv::Mat& bgr, const BackgroundColours& background);

  //! Blue, green and red gains of the latest frame against the learned background.
  const cv::Vec3d& gains() const { return gains_; }

 private:
  //! The gains the samples' table pixels show against `reference` (BGR), corrected by `gains_`
  //! first; false when too few samples are the table's.
  bool Estimate(const BackgroundGaussian& table, const cv::Vec3f& reference, cv::Vec3d& out);
  //! `bgr` divided by the gains, or itself within the deadband.
  const cv::Mat& Apply(const cv::Mat& bgr);

  ExposureConfig config_;
  cv::Vec3d gains_{1.0, 1.0, 1.0};
  std::optional<cv::Vec3d> table_lab_;  //!< the table's colour when the background was first learned
  cv::Mat samples_, corrected_samples_, corrected_;
  std::vector<float> channel_[3];
};

}  // namespace simrip::sensing
