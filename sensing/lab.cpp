// SimRip — BGR to 8-bit Lab.
#include "sensing/lab.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {

cv::Mat ToLab(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("ToLab: the image must be CV_8UC3 BGR");
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  return lab;
}

}  // namespace simrip::sensing
