// SimRip — the skin-colour head detector: a Gaussian skin test on the box-filtered frame,
// connected regions, the head rules, and the ray cut with the surface around the table.
#include "sensing/user_head.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

constexpr std::array<std::uint8_t, 3> kSimulatedSkin{224, 172, 138};
constexpr double kSimulatedAmbient = 0.35;
constexpr double kSkinNoiseSd = 0.75;

//! Area over the minimum enclosing circle's, from the region's outer contour.
double CircleFill(const cv::Mat& labels, const Region& region) {
  const cv::Rect padded = (region.box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, labels.cols, labels.rows);
  cv::Mat mask = labels(padded) == region.label;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return 0.0;
  const auto& outline = *std::max_element(contours.begin(), contours.end(),
                                          [](const auto& a, const auto& b) { return a.size() < b.size(); });
  cv::Point2f centre;
  float radius = 0.0f;
  cv::minEnclosingCircle(outline, centre, radius);
  // The contour runs through pixel centres, so the region's pixels reach half a pixel further.
  const double r = radius + 0.5;
  return region.area / (std::numbers::pi * r * r);
}

}  // namespace

double SkinModel::DistanceSquared(const cv::Vec3d& lab) const {
  const cv::Vec3d d = lab - mean;
  return d.dot(inverse_covariance * d);
}

SkinModel FitSkinModel(const std::vector<cv::Vec3d>& samples, double noise_sd) {
  if (samples.size() < 2) throw std::invalid_argument("FitSkinModel: needs at least two samples");
  if (!(noise_sd > 0.0)) throw std::invalid_argument("FitSkinModel: the noise floor must be positive");
  cv::Vec3d mean;
  for (const cv::Vec3d& s : samples) mean += s;
  mean *= 1.0 / static_cast<double>(samples.size());
  cv::Matx33d covariance = cv::Matx33d::zeros();
  for (const cv::Vec3d& s : samples) covariance += (s - mean) * (s - mean).t();
  covariance *= 1.0 / static_cast<double>(samples.size() - 1);
  covariance += cv::Matx33d::eye() * (noise_sd * noise_sd);
  return {mean, covariance.inv(cv::DECOMP_CHOLESKY)};
}

SkinModel ShadedColourModel(const std::array<std::uint8_t, 3>& rgb, double min_intensity, double noise_sd) {
  if (!(min_intensity > 0.0 && min_intensity < 1.0)) {
    throw std::invalid_argument("ShadedColourModel: the darkest intensity must lie in (0, 1)");
  }
  // One step per 8-bit level of the brightest channel, as the renderer rounds.
  const int brightest = std::max({rgb[0], rgb[1], rgb[2]});
  const int steps = std::max(2, static_cast<int>(std::ceil((1.0 - min_intensity) * brightest)) + 1);
  cv::Mat bgr(1, steps, CV_8UC3);
  for (int i = 0; i < steps; ++i) {
    const double intensity = min_intensity + (1.0 - min_intensity) * i / (steps - 1);
    const auto channel = [intensity](std::uint8_t c) { return cv::saturate_cast<std::uint8_t>(c * intensity); };
    bgr.at<cv::Vec3b>(0, i) = {channel(rgb[2]), channel(rgb[1]), channel(rgb[0])};
  }
  cv::Mat lab;
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  std::vector<cv::Vec3d> samples;
  samples.reserve(steps);
  for (int i = 0; i < steps; ++i) {
    const cv::Vec3b& p = lab.at<cv::Vec3b>(0, i);
    samples.emplace_back(p[0], p[1], p[2]);
  }
  return FitSkinModel(samples, noise_sd);
}

SkinModel DefaultSkinModel() {
  static const SkinModel model = ShadedColourModel(kSimulatedSkin, kSimulatedAmbient, kSkinNoiseSd);
  return model;
}

std::optional<Eigen::Vector3d> RayOnSurface(const HeadSurface& surface, const Eigen::Vector3d& eye_W,
                                            const Eigen::Vector3d& direction_W) {
  // Drop the components along the axis (none for a sphere), then |P (e - c + t d)|² = R².
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - surface.axis * surface.axis.transpose();
  const Eigen::Vector3d e = P * (eye_W - surface.centre), d = P * direction_W;
  const double a = d.squaredNorm(), b = 2.0 * e.dot(d), c = e.squaredNorm() - surface.radius * surface.radius;
  if (a < 1e-12) return std::nullopt;  // along a cylinder's axis
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return std::nullopt;
  const double t = (-b + std::sqrt(discriminant)) / (2.0 * a);  // the farther crossing
  if (t <= 0.0) return std::nullopt;
  return eye_W + t * direction_W;
}

cv::Mat SkinMask(const cv::Mat& lab, const UserHeadConfig& config) {
  if (lab.type() != CV_8UC3) throw std::invalid_argument("SkinMask: the frame must be 8-bit Lab (CV_8UC3)");
  cv::Mat smooth;
  if (config.smoothing > 1) {
    cv::blur(lab, smooth, cv::Size(config.smoothing, config.smoothing));
  } else {
    smooth = lab;
  }
  cv::Mat mask(lab.size(), CV_8UC1);
  const SkinModel& skin = config.skin;
  for (int r = 0; r < smooth.rows; ++r) {
    const auto* x = smooth.ptr<cv::Vec3b>(r);
    auto* m = mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < smooth.cols; ++c) {
      const cv::Vec3d v(x[c][0], x[c][1], x[c][2]);
      m[c] = skin.DistanceSquared(v) < config.max_distance_squared ? 255 : 0;
    }
  }
  return mask;
}

std::vector<UserHead> SkinCandidates(const cv::Mat& lab, const render::Intrinsics& intrinsics,
                                     const Eigen::Isometry3d& X_WC, const UserHeadConfig& config) {
  if (lab.cols != intrinsics.width || lab.rows != intrinsics.height) {
    throw std::invalid_argument("SkinCandidates: the frame's size differs from the camera's");
  }
  cv::Mat labels;
  return SkinCandidatesInMask(SkinMask(lab, config), intrinsics, X_WC, config, labels);
}

std::vector<UserHead> SkinCandidatesInMask(const cv::Mat& mask, const render::Intrinsics& intrinsics,
                                           const Eigen::Isometry3d& X_WC, const UserHeadConfig& config,
                                           cv::Mat& labels) {
  const std::vector<Region> regions = FindRegions(mask, config.min_area, labels);
  std::vector<UserHead> candidates;
  for (const Region& region : regions) {
    const Eigen::Vector3d ray_C = render::PixelRay(intrinsics, region.centroid.x, region.centroid.y);
    const auto p_W = RayOnSurface(config.surface, X_WC.translation(), X_WC.linear() * ray_C);
    if (!p_W) continue;
    // As in table_projection: a pixel θ off the axis spans cos³θ less solid angle, so the
    // area across the line of sight is A_px · z_C² · cos θ / (fx · fy).
    const double depth = (X_WC.inverse() * *p_W).z();
    const double cos_theta = 1.0 / ray_C.norm();
    const double area = region.area * depth * depth * cos_theta / (intrinsics.fx * intrinsics.fy);
    candidates.push_back({*p_W, 2.0 * std::sqrt(area / std::numbers::pi), CircleFill(labels, region), region});
  }
  return candidates;
}

bool LooksLikeHead(const UserHead& candidate, const UserHeadConfig& config) {
  return candidate.circle_fill >= config.min_circle_fill && candidate.diameter >= config.min_diameter &&
         candidate.diameter <= config.max_diameter && candidate.p_W.z() >= config.min_height;
}

std::optional<UserHead> FindUserHead(const cv::Mat& lab, const render::Intrinsics& intrinsics,
                                     const Eigen::Isometry3d& X_WC, const UserHeadConfig& config) {
  std::optional<UserHead> best;
  for (const UserHead& candidate : SkinCandidates(lab, intrinsics, X_WC, config)) {
    if (!LooksLikeHead(candidate, config)) continue;
    if (!best || candidate.region.area > best->region.area) best = candidate;
  }
  return best;
}

}  // namespace simrip::sensing
