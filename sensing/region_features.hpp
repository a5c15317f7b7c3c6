// SimRip — what a region looks like: its size and place in the image, its colour in Lab with
// its spread, and whether its outline is round (a ball) or cornered (a block).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sensing/regions.hpp"

namespace simrip::sensing {

enum class Shape : std::uint8_t { kRound, kSquare };

struct ShapeConfig {
  //! The outline is simplified (Douglas–Peucker) to within this fraction of the region's
  //! equivalent radius sqrt(area/π), and at least one pixel, so staircase steps vanish.
  double corner_tolerance = 0.08;
  //! A block's silhouette simplifies to 4–6 corners (its top, plus the side faces in view); a
  //! ball's, an ellipse, needs many short chords within the same tolerance (≥ 8 at 0.08 R).
  //! The line between them lies midway, one corner clear of each: a blunt corner of a block,
  //! rounded by the image's blur and seen from low and near, splits into two vertices about
  //! every other frame of a still head, and a limit of 6 made that block a ball in those frames.
  int max_square_corners = 7;
};

struct RegionFeatures {
  Region region;
  cv::Vec3d mean_lab;           //!< OpenCV 8-bit Lab
  cv::Matx33d lab_covariance;   //!< spread of the region's pixels about the mean
  int corners = 0;              //!< vertices of the simplified outline
  double rect_fill = 0.0;       //!< area / area of the minimum-area rectangle (π/4 a disc, 1 a square)
  Shape shape = Shape::kRound;
};

//! Features of every region, in the order given. `lab` is the frame in 8-bit Lab, `labels` the
//! label image FindRegions filled. Throws std::invalid_argument on mismatched images.
std::vector<RegionFeatures> DescribeRegions(const cv::Mat& lab, const cv::Mat& labels,
                                            const std::vector<Region>& regions, const ShapeConfig& config = {});

}  // namespace simrip::sensing
