// SimRip — connected foreground regions of a mask, small ones dropped.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace simrip::sensing {

//! One 8-connected component of the foreground mask.
struct Region {
  int label = 0;          //!< its value in the label image
  int area = 0;           //!< pixels
  cv::Rect box;           //!< bounding box, pixels
  cv::Point2d centroid;   //!< (u, v) = (column, row), pixel centres at integers
  //! The label of the region of several colours this one was cut from (SplitByColour), shared
  //! by every part of it; 0 for a region as found.
  int cut_from = 0;
};

//! Components of at least `min_area` pixels, in label order. `labels` (CV_32SC1) receives the
//! label image; dropped components keep their labels there. Uses CCL_BBDT, 3x faster than
//! OpenCV's default on one thread. Throws std::invalid_argument unless the mask is CV_8UC1.
std::vector<Region> FindRegions(const cv::Mat& foreground, int min_area, cv::Mat& labels);

}  // namespace simrip::sensing
