// SimRip — the background colour model: one Gaussian per pixel in CIE Lab, learned from frames
// of the empty scene and then slowly updated where the frame looks like background. A pixel is
// foreground when it is improbable under its pixel's Gaussian.
#pragma once

#include <opencv2/core.hpp>

namespace simrip::sensing {

struct BackgroundConfig {
  //! Weight of a new frame in the running mean and variance once trained: about 1/α frames of
  //! memory (2 s at 10 Hz), slow enough that an object standing still is not absorbed quickly.
  float learning_rate = 0.05f;
  //! Per-channel variance floor, Lab units²: a pixel seen constant during learning still
  //! tolerates 8-bit quantisation and a sensor's noise (1.5 units standard deviation).
  float min_variance = 2.25f;
  //! Foreground when the squared Mahalanobis distance exceeds this. Background pixels follow a
  //! χ² law with 3 degrees of freedom; 30 is exceeded with probability ≈ 1e-6, about one stray
  //! pixel per 640x480 frame, while the tokens sit tens of standard deviations from the table.
  float threshold_squared = 30.0f;
};

//! Converts a BGR camera image (CV_8UC3) to OpenCV's 8-bit Lab: L scaled to 0..255, a and b
//! offset by 128. The models and features all work in this space.
cv::Mat ToLab(const cv::Mat& bgr);

class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundConfig& config = {});

  //! Adds one training frame (8-bit Lab) with equal weight to every earlier one (Welford's
  //! running mean and variance). Throws std::invalid_argument on a size or type change.
  void Learn(const cv::Mat& lab);
  //! Blends the frame in at the learning rate where `foreground` is 0, so slow lighting drift
  //! is followed but objects are not learned as table. Throws if not trained or on bad sizes.
  void Update(const cv::Mat& lab, const cv::Mat& foreground);
  //! 255 where the pixel is foreground, 0 elsewhere (CV_8UC1). Throws if not trained.
  void Segment(const cv::Mat& lab, cv::Mat& foreground) const;

  int frames_learned() const { return frames_; }  //!< training frames so far
  const cv::Mat& mean() const { return mean_; }   //!< CV_32FC3, Lab
  const cv::Mat& variance() const { return variance_; }  //!< CV_32FC3, per channel, floored

 private:
  void CheckFrame(const cv::Mat& lab) const;
  void RefreshInverse();

  BackgroundConfig config_;
  int frames_ = 0;
  cv::Mat mean_;
  cv::Mat m2_;  //!< Welford's sum of squared deviations, while learning
  cv::Mat variance_;
  cv::Mat inverse_variance_;  //!< kept so Segment is multiply-adds only
};

}  // namespace simrip::sensing
