// SimRip — BGR to 8-bit Lab and back.
#include "sensing/lab.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {

cv::Mat ToLab(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("ToLab: the image must be CV_8UC3 BGR");
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  return lab;
}

cv::Vec3f BgrOfLab(const cv::Vec3d& lab) {
  cv::Mat one(1, 1, CV_8UC3, cv::Scalar(std::round(lab[0]), std::round(lab[1]), std::round(lab[2])));
  cv::Mat bgr;
  cv::cvtColor(one, bgr, cv::COLOR_Lab2BGR);
  return bgr.at<cv::Vec3b>(0);
}

}  // namespace simrip::sensing
