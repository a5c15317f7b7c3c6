// SimRip — the per-pixel Gaussian background model in Lab.
#include "sensing/background_model.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {

cv::Mat ToLab(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("ToLab: the image must be CV_8UC3 BGR");
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  return lab;
}

BackgroundModel::BackgroundModel(const BackgroundConfig& config) : config_(config) {
  if (!(config.learning_rate > 0.0f && config.learning_rate <= 1.0f)) {
    throw std::invalid_argument("BackgroundModel: the learning rate must be in (0, 1]");
  }
  if (!(config.min_variance > 0.0f) || !(config.threshold_squared > 0.0f)) {
    throw std::invalid_argument("BackgroundModel: the variance floor and threshold must be positive");
  }
}

void BackgroundModel::CheckFrame(const cv::Mat& lab) const {
  if (lab.type() != CV_8UC3) throw std::invalid_argument("BackgroundModel: frames must be 8-bit Lab (CV_8UC3)");
  if (frames_ > 0 && lab.size() != mean_.size()) {
    throw std::invalid_argument("BackgroundModel: the frame size differs from the learned one");
  }
}

void BackgroundModel::Learn(const cv::Mat& lab) {
  CheckFrame(lab);
  if (frames_ == 0) {
    mean_ = cv::Mat::zeros(lab.size(), CV_32FC3);
    m2_ = cv::Mat::zeros(lab.size(), CV_32FC3);
  }
  ++frames_;
  const float inv_n = 1.0f / static_cast<float>(frames_);
  for (int r = 0; r < lab.rows; ++r) {
    const auto* x = lab.ptr<cv::Vec3b>(r);
    auto* mean = mean_.ptr<cv::Vec3f>(r);
    auto* m2 = m2_.ptr<cv::Vec3f>(r);
    for (int c = 0; c < lab.cols; ++c) {
      for (int k = 0; k < 3; ++k) {
        const float v = x[c][k];
        const float d = v - mean[c][k];
        mean[c][k] += d * inv_n;
        m2[c][k] += d * (v - mean[c][k]);
      }
    }
  }
  // One frame has no spread: the floor alone stands for the variance until there are more.
  variance_ = frames_ > 1 ? m2_ / static_cast<double>(frames_ - 1) : cv::Mat::zeros(lab.size(), CV_32FC3);
  RefreshInverse();
}

void BackgroundModel::RefreshInverse() {
  variance_ = cv::max(variance_, config_.min_variance);
  cv::divide(1.0, variance_, inverse_variance_);
}

void BackgroundModel::Update(const cv::Mat& lab, const cv::Mat& foreground) {
  if (frames_ == 0) throw std::logic_error("BackgroundModel: update before learning");
  CheckFrame(lab);
  if (foreground.type() != CV_8UC1 || foreground.size() != lab.size()) {
    throw std::invalid_argument("BackgroundModel: the mask must be CV_8UC1 of the frame's size");
  }
  m2_.release();  // learning is over: the exponential update keeps its own variance
  const float a = config_.learning_rate;
  for (int r = 0; r < lab.rows; ++r) {
    const auto* x = lab.ptr<cv::Vec3b>(r);
    const auto* fg = foreground.ptr<std::uint8_t>(r);
    auto* mean = mean_.ptr<cv::Vec3f>(r);
    auto* var = variance_.ptr<cv::Vec3f>(r);
    for (int c = 0; c < lab.cols; ++c) {
      if (fg[c] != 0) continue;
      for (int k = 0; k < 3; ++k) {
        const float d = static_cast<float>(x[c][k]) - mean[c][k];
        mean[c][k] += a * d;
        var[c][k] = (1.0f - a) * (var[c][k] + a * d * d);
      }
    }
  }
  RefreshInverse();
}

void BackgroundModel::Segment(const cv::Mat& lab, cv::Mat& foreground) const {
  if (frames_ == 0) throw std::logic_error("BackgroundModel: segment before learning");
  CheckFrame(lab);
  foreground.create(lab.size(), CV_8UC1);
  const float t = config_.threshold_squared;
  for (int r = 0; r < lab.rows; ++r) {
    const auto* x = lab.ptr<cv::Vec3b>(r);
    const auto* mean = mean_.ptr<cv::Vec3f>(r);
    const auto* iv = inverse_variance_.ptr<cv::Vec3f>(r);
    auto* out = foreground.ptr<std::uint8_t>(r);
    for (int c = 0; c < lab.cols; ++c) {
      const float d0 = x[c][0] - mean[c][0], d1 = x[c][1] - mean[c][1], d2 = x[c][2] - mean[c][2];
      const float m = d0 * d0 * iv[c][0] + d1 * d1 * iv[c][1] + d2 * d2 * iv[c][2];
      out[c] = m > t ? 255 : 0;
    }
  }
}

}  // namespace simrip::sensing
