// SimRip tests — a face drawn for OpenCV's stock frontal cascade to find, standing in for a
// real user's face in frames the simulator does not render.
#pragma once

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace simrip::testing {

//! Draws a face onto `bgr` whose cascade box is ≈ `box` pixels wide and centred at `centre`.
//! Measured on this drawing: the stock cascade's box is ≈ 1.36 times the face oval's width
//! (it takes in the hair at the sides) and centred ≈ 0.105 oval widths below the oval's
//! centre, to within 2 % of the box and ±8 % in size for boxes from 40 to 250 pixels.
inline void DrawFace(cv::Mat& bgr, cv::Point2d centre, double box) {
  const double w = box / 1.36;
  const cv::Point2d c(centre.x, centre.y - 0.105 * w);
  constexpr int kShift = 4;  // sub-pixel positions for cv::ellipse
  const auto at = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((c.x + x * w) * (1 << kShift))),
                     static_cast<int>(std::lround((c.y + y * w) * (1 << kShift))));
  };
  const auto axes = [&](double a, double b) {
    return cv::Size(static_cast<int>(std::lround(a * w * (1 << kShift))),
                    static_cast<int>(std::lround(b * w * (1 << kShift))));
  };
  const auto oval = [&](double x, double y, double a, double b, double angle, double from, double to,
                        const cv::Scalar& colour) {
    cv::ellipse(bgr, at(x, y), axes(a, b), angle, from, to, colour, cv::FILLED, cv::LINE_AA, kShift);
  };
  const cv::Scalar hair(40, 50, 70), skin(150, 180, 225), shade(90, 110, 150), iris(50, 50, 60),
      brow(50, 60, 80), bridge(175, 200, 240), lips(90, 90, 160);
  oval(0.0, -0.12, 0.56, 0.72, 0, 0, 360, hair);   // hair, behind the face
  oval(0.0, 0.05, 0.50, 0.68, 0, 0, 360, skin);    // the face
  oval(0.0, -0.55, 0.52, 0.25, 0, 180, 360, hair);  // the hairline
  for (const int side : {-1, 1}) {
    oval(side * 0.2, -0.02, 0.14, 0.08, 0, 0, 360, shade);             // eye socket
    oval(side * 0.2, -0.01, 0.08, 0.04, 0, 0, 360, iris);              // eye
    oval(side * 0.2, -0.13, 0.13, 0.03, side * 5.0, 0, 360, brow);     // brow
  }
  oval(0.0, 0.12, 0.05, 0.16, 0, 0, 360, bridge);  // nose bridge, lit
  oval(0.0, 0.27, 0.10, 0.035, 0, 0, 360, shade);  // under the nose
  oval(0.0, 0.42, 0.17, 0.045, 0, 0, 360, lips);   // mouth
  // Soften the drawing's edges as a lens does, over the face only.
  const cv::Rect around = cv::Rect(static_cast<int>(c.x - w), static_cast<int>(c.y - w), static_cast<int>(2 * w),
                                   static_cast<int>(2 * w)) &
                          cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat patch = bgr(around);
  cv::GaussianBlur(patch, patch, cv::Size(0, 0), std::max(0.5, 0.02 * w));
}

}  // namespace simrip::testing
