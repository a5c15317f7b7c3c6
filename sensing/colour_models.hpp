// SimRip — foreground colour models learned online: one Gaussian per object colour over the
// mean Lab colours of the regions that showed it. A region joins the nearest model within a
// Mahalanobis bound, or starts a new colour.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace simrip::sensing {

struct ColourModelsConfig {
  //! Standard-deviation floor per Lab channel (8-bit units) of a model: a colour's first region
  //! says nothing of its spread. L is loose because shading moves a region's mean lightness by
  //! tens of units (a ball's dark side, a block's side faces); a and b move a few units only,
  //! while the token colours lie ≥ 25 units apart in b or a (blue and purple the closest).
  cv::Vec3d min_sd{25.0, 6.0, 6.0};
  //! A region farther than this Mahalanobis distance from every model starts a new one.
  double max_distance = 3.0;
};

//! One colour: the running mean and variance (Welford, per channel) of its regions' means.
struct ColourModel {
  cv::Vec3d mean;
  cv::Vec3d m2;     //!< sum of squared deviations from the mean
  int regions = 0;  //!< regions learned
};

class ColourModels {
 public:
  explicit ColourModels(const ColourModelsConfig& config = {});

  //! The model nearest to `lab` (a region's mean, 8-bit Lab) within max_distance; -1 if none.
  int Classify(const cv::Vec3d& lab) const;
  //! Classifies `lab`, then learns it into that model, or into a new one; returns the index.
  int Learn(const cv::Vec3d& lab);
  //! Mahalanobis distance from `lab` to model `index`, with the floored per-channel variance.
  double Distance(int index, const cv::Vec3d& lab) const;

  const std::vector<ColourModel>& models() const { return models_; }  //!< in order of discovery

 private:
  ColourModelsConfig config_;
  std::vector<ColourModel> models_;
};

}  // namespace simrip::sensing
