#include "perception/colour_names.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include <opencv2/imgproc.hpp>

namespace simrip {
namespace {

//! Below this distance from Lab's grey axis (8-bit a, b units) a colour has no reliable hue:
//! the camera's noise and the table's reflection move a grey region's mean by a few units.
constexpr double kMinChroma = 15.0;

struct NamedHue {
  std::string_view name;
  std::array<std::uint8_t, 3> rgb;
};

//! Basic colour terms with a clear hue, each at a typical saturated sRGB value.
constexpr std::array<NamedHue, 6> kHues{{{"red", {200, 30, 30}},
                                         {"orange", {240, 130, 20}},
                                         {"yellow", {230, 210, 40}},
                                         {"green", {30, 170, 50}},
                                         {"blue", {40, 60, 220}},
                                         {"purple", {140, 40, 170}}}};

double HueOf(double a, double b) { return std::atan2(b - 128.0, a - 128.0); }

double AngleBetween(double x, double y) {
  const double d = std::fabs(x - y);
  return std::min(d, 2.0 * std::numbers::pi - d);
}

std::array<std::uint8_t, 3> RgbOf(const Eigen::Vector3d& lab) {
  cv::Mat pixel(1, 1, CV_8UC3);
  for (int c = 0; c < 3; ++c) pixel.at<cv::Vec3b>(0, 0)[c] = cv::saturate_cast<std::uint8_t>(lab[c]);
  cv::cvtColor(pixel, pixel, cv::COLOR_Lab2BGR);
  const cv::Vec3b bgr = pixel.at<cv::Vec3b>(0, 0);
  return {bgr[2], bgr[1], bgr[0]};
}

}  // namespace

Eigen::Vector3d LabOfRgb(const std::array<std::uint8_t, 3>& rgb) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(rgb[2], rgb[1], rgb[0]));
  cv::cvtColor(pixel, pixel, cv::COLOR_BGR2Lab);
  const cv::Vec3b lab = pixel.at<cv::Vec3b>(0, 0);
  return Eigen::Vector3d(lab[0], lab[1], lab[2]);
}

Eigen::Vector2d ChromaAtLightness(const Eigen::Vector3d& lab, double lightness) {
  // L* = L · 100 / 255 in OpenCV's 8-bit Lab.
  const double scale = (lightness * 100.0 / 255.0 + 16.0) / (lab[0] * 100.0 / 255.0 + 16.0);
  return scale * Eigen::Vector2d(lab[1] - 128.0, lab[2] - 128.0);
}

Color NameColour(const Eigen::Vector3d& lab) {
  Color colour;
  colour.rgb = RgbOf(lab);
  if (std::hypot(lab[1] - 128.0, lab[2] - 128.0) < kMinChroma) {
    colour.name = lab[0] < 70.0 ? "black" : lab[0] > 200.0 ? "white" : "grey";
    return colour;
  }
  static const std::array<double, kHues.size()> kHueAngles = [] {
    std::array<double, kHues.size()> angles{};
    for (std::size_t i = 0; i < kHues.size(); ++i) {
      const Eigen::Vector3d lab_i = LabOfRgb(kHues[i].rgb);
      angles[i] = HueOf(lab_i[1], lab_i[2]);
    }
    return angles;
  }();
  const double hue = HueOf(lab[1], lab[2]);
  std::size_t best = 0;
  for (std::size_t i = 1; i < kHues.size(); ++i) {
    if (AngleBetween(hue, kHueAngles[i]) < AngleBetween(hue, kHueAngles[best])) best = i;
  }
  colour.name = kHues[best].name;
  return colour;
}

}  // namespace simrip
