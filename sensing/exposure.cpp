#include "sensing/exposure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sensing/lab.hpp"

namespace simrip::sensing {
namespace {

float Median(std::vector<float>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

//! Lab units within which a relearned background colour is still the table first learned.
constexpr double kSameSurface = 10.0;

}  // namespace

ExposureTracker::ExposureTracker(const ExposureConfig& config) : config_(config) {
  if (config.stride < 1 || !(config.gate_squared > 0.0) || !(config.min_table_share > 0.0 && config.min_table_share <= 1.0) ||
      !(config.deadband >= 0.0)) {
    throw std::invalid_argument("ExposureTracker: stride ≥ 1, gate > 0, table share in (0, 1] and deadband ≥ 0");
  }
}

bool ExposureTracker::Estimate(const BackgroundGaussian& table, const cv::Vec3f& reference, cv::Vec3d& out) {
  cv::multiply(samples_, cv::Scalar(1.0 / gains_[0], 1.0 / gains_[1], 1.0 / gains_[2]), corrected_samples_);
  const cv::Mat lab = ToLab(corrected_samples_);
  for (auto& channel : channel_) channel.clear();
  for (int row = 0; row < lab.rows; ++row) {
    const cv::Vec3b* l = lab.ptr<cv::Vec3b>(row);
    const cv::Vec3b* raw = samples_.ptr<cv::Vec3b>(row);
    for (int col = 0; col < lab.cols; ++col) {
      const cv::Vec3d d = cv::Vec3d(l[col][0], l[col][1], l[col][2]) - table.mean;
      if (d.dot(table.inverse * d) > config_.gate_squared) continue;
      for (int k = 0; k < 3; ++k) channel_[k].push_back(raw[col][k]);
    }
  }
  if (static_cast<double>(channel_[0].size()) < config_.min_table_share * static_cast<double>(samples_.total())) {
    return false;
  }
  for (int k = 0; k < 3; ++k) out[k] = Median(channel_[k]) / std::max(reference[k], 1.0f);
  return true;
}

const cv::Mat& ExposureTracker::Correct(const cv::Mat& bgr, const BackgroundColours& background) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("ExposureTracker: frames must be 8-bit BGR (CV_8UC3)");
  if (!background.trained()) return bgr;
  // The table is the largest colour when the background is first learned; later learnings
  // may rank the floor or the backdrop first, so the table is the colour nearest it then.
  if (!table_lab_) table_lab_ = background.gaussians().front().mean;
  const BackgroundGaussian* nearest = nullptr;
  for (const BackgroundGaussian& g : background.gaussians()) {
    if (!nearest || cv::norm(g.mean - *table_lab_) < cv::norm(nearest->mean - *table_lab_)) nearest = &g;
  }
  if (cv::norm(nearest->mean - *table_lab_) > kSameSurface) return Apply(bgr);
  const BackgroundGaussian& table = *nearest;
  const cv::Vec3f reference = BgrOfLab(table.mean);
  cv::resize(bgr, samples_, cv::Size(std::max(1, bgr.cols / config_.stride), std::max(1, bgr.rows / config_.stride)), 0,
             0, cv::INTER_NEAREST);
  cv::Vec3d estimate;
  if (!Estimate(table, reference, estimate)) return Apply(bgr);  // the table is not in view: the last gains hold
  gains_ = estimate;
  // Refined once more from the table as corrected by the new gains.
  if (Estimate(table, reference, estimate)) gains_ = estimate;
  return Apply(bgr);
}

const cv::Mat& ExposureTracker::Apply(const cv::Mat& bgr) {
  const bool unchanged = std::abs(gains_[0] - 1.0) <= config_.deadband && std::abs(gains_[1] - 1.0) <= config_.deadband &&
                         std::abs(gains_[2] - 1.0) <= config_.deadband;
  if (unchanged) return bgr;
  cv::multiply(bgr, cv::Scalar(1.0 / gains_[0], 1.0 / gains_[1], 1.0 / gains_[2]), corrected_);
  return corrected_;
}

}  // namespace simrip::sensing
