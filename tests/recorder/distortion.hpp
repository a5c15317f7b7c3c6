// SimRip tests — what a camera with lens distortion records: a pinhole frame warped by
// OpenCV's distortion model, for frames a real, uncorrected lens would give.
#pragma once

#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace simrip::testing {

//! For each pixel a camera of matrix `k` and `distortion` records, where its ray goes through
//! the pinhole frame of the same matrix: remap tables, made once per lens and size.
struct Lens {
  cv::Mat map_x, map_y;

  Lens(cv::Size size, const cv::Matx33d& k, const cv::Mat& distortion)
      : map_x(size, CV_32FC1), map_y(size, CV_32FC1) {
    std::vector<cv::Point2f> recorded;
    for (int v = 0; v < size.height; ++v) {
      for (int u = 0; u < size.width; ++u) recorded.emplace_back(static_cast<float>(u), static_cast<float>(v));
    }
    std::vector<cv::Point2f> ideal;
    cv::undistortPoints(recorded, ideal, k, distortion, cv::noArray(), k);
    for (int i = 0; i < static_cast<int>(ideal.size()); ++i) {
      map_x.at<float>(i / size.width, i % size.width) = ideal[i].x;
      map_y.at<float>(i / size.width, i % size.width) = ideal[i].y;
    }
  }

  //! What this lens records of the pinhole frame `pinhole`.
  cv::Mat Record(const cv::Mat& pinhole) const {
    cv::Mat out;
    cv::remap(pinhole, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    return out;
  }
};

}  // namespace simrip::testing
