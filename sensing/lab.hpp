// SimRip — the colour space of sensing: OpenCV's 8-bit CIE Lab, in which the background and
// object colour models, the skin model and the region features all work.
#pragma once

#include <opencv2/core.hpp>

namespace simrip::sensing {

//! Converts a BGR camera image (CV_8UC3) to OpenCV's 8-bit Lab: L scaled to 0..255, a and b
//! offset by 128. Throws std::invalid_argument on any other type.
cv::Mat ToLab(const cv::Mat& bgr);

//! One 8-bit Lab colour (any real values, rounded) in 8-bit BGR.
cv::Vec3f BgrOfLab(const cv::Vec3d& lab);

}  // namespace simrip::sensing
