// SimRip — region features: colour moments in one pass over the label image, shape from each
// region's outer contour.
#include "sensing/region_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

//! Sums of Lab and of its outer products, per region.
struct ColourMoments {
  double n = 0.0;
  cv::Vec3d sum;
  cv::Matx33d sum_sq;
};

std::vector<ColourMoments> Moments(const cv::Mat& lab, const cv::Mat& labels, const std::vector<Region>& regions) {
  std::vector<ColourMoments> moments(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const cv::Rect& box = regions[i].box;
    for (int r = box.y; r < box.y + box.height; ++r) {
      const auto* x = lab.ptr<cv::Vec3b>(r);
      const int* l = labels.ptr<int>(r);
      ColourMoments& m = moments[i];
      for (int c = box.x; c < box.x + box.width; ++c) {
        if (l[c] != regions[i].label) continue;
        const cv::Vec3d v(x[c][0], x[c][1], x[c][2]);
        m.n += 1.0;
        m.sum += v;
        m.sum_sq += v * v.t();
      }
    }
  }
  return moments;
}

void DescribeShape(const cv::Mat& labels, const ShapeConfig& config, RegionFeatures& f) {
  const cv::Rect& box = f.region.box;
  // One pixel of margin so the contour of a region touching its box is closed all round.
  const cv::Rect padded = (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, labels.cols, labels.rows);
  cv::Mat mask = labels(padded) == f.region.label;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return;
  const auto& outline = *std::max_element(contours.begin(), contours.end(),
                                          [](const auto& a, const auto& b) { return a.size() < b.size(); });
  const double radius = std::sqrt(f.region.area / std::numbers::pi);
  std::vector<cv::Point> corners;
  cv::approxPolyDP(outline, corners, std::max(1.0, config.corner_tolerance * radius), true);
  f.corners = static_cast<int>(corners.size());
  const cv::Size2f rect = cv::minAreaRect(outline).size;
  f.rect_fill = rect.area() > 0.0f ? f.region.area / static_cast<double>(rect.area()) : 0.0;
  f.shape = f.corners <= config.max_square_corners ? Shape::kSquare : Shape::kRound;
}

}  // namespace

std::vector<RegionFeatures> DescribeRegions(const cv::Mat& lab, const cv::Mat& labels,
                                            const std::vector<Region>& regions, const ShapeConfig& config) {
  if (lab.type() != CV_8UC3 || labels.type() != CV_32SC1 || lab.size() != labels.size()) {
    throw std::invalid_argument("DescribeRegions: needs an 8-bit Lab frame and its CV_32S label image");
  }
  const std::vector<ColourMoments> moments = Moments(lab, labels, regions);
  std::vector<RegionFeatures> features(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    RegionFeatures& f = features[i];
    f.region = regions[i];
    const ColourMoments& m = moments[i];
    f.mean_lab = m.sum / m.n;
    f.lab_covariance = m.sum_sq * (1.0 / m.n) - f.mean_lab * f.mean_lab.t();
    DescribeShape(labels, config, f);
  }
  return features;
}

}  // namespace simrip::sensing
