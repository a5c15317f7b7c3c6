// SimRip — online Gaussian colour models.
#include "sensing/colour_models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace simrip::sensing {

ColourModels::ColourModels(const ColourModelsConfig& config) : config_(config) {
  for (int k = 0; k < 3; ++k) {
    if (!(config.min_sd[k] > 0.0)) throw std::invalid_argument("ColourModels: the sd floor must be positive");
  }
  if (!(config.max_distance > 0.0)) throw std::invalid_argument("ColourModels: the distance bound must be positive");
}

double ColourModels::Distance(int index, const cv::Vec3d& lab) const {
  const ColourModel& m = models_.at(static_cast<std::size_t>(index));
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double sample = m.regions > 1 ? m.m2[k] / (m.regions - 1) : 0.0;
    const double variance = std::max(sample, config_.min_sd[k] * config_.min_sd[k]);
    const double d = lab[k] - m.mean[k];
    d2 += d * d / variance;
  }
  return std::sqrt(d2);
}

int ColourModels::Classify(const cv::Vec3d& lab) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(models_.size()); ++i) {
    const double d = Distance(i, lab);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best_distance <= config_.max_distance ? best : -1;
}

int ColourModels::Learn(const cv::Vec3d& lab) {
  int index = Classify(lab);
  if (index < 0) {
    models_.push_back({});
    index = static_cast<int>(models_.size()) - 1;
  }
  ColourModel& m = models_[static_cast<std::size_t>(index)];
  ++m.regions;
  const cv::Vec3d d = lab - m.mean;
  m.mean += d * (1.0 / m.regions);
  for (int k = 0; k < 3; ++k) m.m2[k] += d[k] * (lab[k] - m.mean[k]);
  return index;
}

}  // namespace simrip::sensing
