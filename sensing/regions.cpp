// SimRip — connected regions through OpenCV's BBDT labelling.
#include "sensing/regions.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {

std::vector<Region> FindRegions(const cv::Mat& foreground, int min_area, cv::Mat& labels) {
  if (foreground.type() != CV_8UC1) throw std::invalid_argument("FindRegions: the mask must be CV_8UC1");
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(foreground, labels, stats, centroids, 8, CV_32S, cv::CCL_BBDT);
  std::vector<Region> regions;
  for (int i = 1; i < n; ++i) {  // label 0 is the background
    const int* s = stats.ptr<int>(i);
    if (s[cv::CC_STAT_AREA] < min_area) continue;
    regions.push_back({i, s[cv::CC_STAT_AREA],
                       cv::Rect(s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT]),
                       cv::Point2d(centroids.at<double>(i, 0), centroids.at<double>(i, 1))});
  }
  return regions;
}

}  // namespace simrip::sensing
