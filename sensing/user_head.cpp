// SimRip — the skin-colour head detector: a Gaussian skin test on the box-filtered frame,
// connected regions, the head rules, and the ray cut with the surface around the table.
#include "sensing/user_head.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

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

namespace {

//! The skin test as a table over (a, b): for 8-bit Lab the squared distance is a convex
//! quadratic in L for each chroma, so the skin pixels of one chroma are a run lo <= L <= hi.
//! The runs are found by evaluating SkinModel::DistanceSquared itself at every L of every
//! chroma whose analytic minimum over L comes near the threshold, so the table gives the very
//! answers of the per-pixel test; a chroma whose answers (through rounding at the threshold)
//! were not one run is listed, and its pixels tested one by one.
class SkinTable {
 public:
  bool Matches(const SkinModel& skin, double max_distance_squared) const {
    return built_ && skin.mean == skin_.mean && skin.inverse_covariance == skin_.inverse_covariance &&
           max_distance_squared == max_distance_squared_;
  }

  void Build(const SkinModel& skin, double max_distance_squared) {
    skin_ = skin;
    max_distance_squared_ = max_distance_squared;
    built_ = true;
    irregular_.clear();
    const cv::Matx33d& A = skin.inverse_covariance;
    const double a00 = A(0, 0), a01 = (A(0, 1) + A(1, 0)) / 2.0, a02 = (A(0, 2) + A(2, 0)) / 2.0;
    const double a11 = A(1, 1), a12 = (A(1, 2) + A(2, 1)) / 2.0, a22 = A(2, 2);
    for (int a = 0; a < 256; ++a) {
      for (int b = 0; b < 256; ++b) {
        const int chroma = a << 8 | b;
        lo_[chroma] = 255;  // no L is skin: L >= 255 and L <= 0 never both hold
        hi_[chroma] = 0;
        const double da = a - skin.mean[1], db = b - skin.mean[2];
        const double linear = a01 * da + a02 * db;
        const double constant = a11 * da * da + 2.0 * a12 * da * db + a22 * db * db;
        if (a00 > 0.0) {
          // The least distance over all real L, with a margin far beyond its rounding.
          const double least = constant - linear * linear / a00;
          const double margin = 1e-6 * (1.0 + std::abs(constant) + linear * linear / a00);
          if (least > max_distance_squared + margin) continue;
        }
        int lo = 256, hi = -1, count = 0;
        for (int l = 0; l < 256; ++l) {
          if (skin.DistanceSquared(cv::Vec3d(l, a, b)) < max_distance_squared) {
            lo = std::min(lo, l);
            hi = l;
            ++count;
          }
        }
        if (count == 0) continue;
        if (count != hi - lo + 1) {
          irregular_.push_back(chroma);
          continue;
        }
        lo_[chroma] = static_cast<std::uint8_t>(lo);
        hi_[chroma] = static_cast<std::uint8_t>(hi);
      }
    }
  }

  //! The mask of one row of 8-bit Lab pixels.
  void ApplyRow(const std::uint8_t* x, int cols, std::uint8_t* m) const {
    const std::uint8_t* lo = lo_.data();
    const std::uint8_t* hi = hi_.data();
    for (int c = 0; c < cols; ++c) {
      const std::uint8_t l = x[3 * c];
      const int chroma = x[3 * c + 1] << 8 | x[3 * c + 2];
      m[c] = static_cast<std::uint8_t>(-static_cast<int>((l >= lo[chroma]) & (l <= hi[chroma])));
    }
    if (irregular_.empty()) [[likely]] return;
    for (int c = 0; c < cols; ++c) {
      const int chroma = x[3 * c + 1] << 8 | x[3 * c + 2];
      if (std::find(irregular_.begin(), irregular_.end(), chroma) == irregular_.end()) continue;
      m[c] = skin_.DistanceSquared(cv::Vec3d(x[3 * c], x[3 * c + 1], x[3 * c + 2])) < max_distance_squared_ ? 255 : 0;
    }
  }

 private:
  bool built_ = false;
  SkinModel skin_;
  double max_distance_squared_ = 0.0;
  //! Skin for lo <= L <= hi, by chroma a << 8 | b; none where lo > hi.
  std::array<std::uint8_t, 1 << 16> lo_, hi_;
  //! Chromas whose skin L (through rounding at the threshold) are not one run: tested per pixel.
  std::vector<int> irregular_;
};

//! cv::blur's k x k mean (BORDER_REFLECT_101, rounded to the nearest level) of 8-bit
//! 3-channel `lab`, one row at a time into `row`, each handed to `use` before the next. For odd
//! k up to 9 only: k² is odd, so no mean is ever half-way between levels, and cv::blur's float
//! scaling is nearer to the exact quotient than any mean is to a rounding boundary; so the
//! two agree to the bit.
template <int k, class Use>
void BoxMeanRows(const cv::Mat& lab, Use use) {
  const int cols = lab.cols, rows = lab.rows, half = k / 2, width = 3 * cols;
  std::vector<int> source_col(static_cast<std::size_t>(cols + 2 * half));
  for (int c = -half; c < cols + half; ++c) source_col[c + half] = cv::borderInterpolate(c, cols, cv::BORDER_REFLECT_101);
  std::vector<std::uint16_t> column(static_cast<std::size_t>(3 * (cols + 2 * half)));  // k rows summed
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width));
  std::array<const std::uint8_t*, k> lines;
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i < k; ++i) {
      lines[i] = lab.ptr<std::uint8_t>(cv::borderInterpolate(r - half + i, rows, cv::BORDER_REFLECT_101));
    }
    std::uint16_t* sum = column.data() + 3 * half;
    for (int i = 0; i < width; ++i) sum[i] = lines[0][i];
    for (int j = 1; j < k; ++j) {
      const std::uint8_t* line = lines[j];
      for (int i = 0; i < width; ++i) sum[i] = static_cast<std::uint16_t>(sum[i] + line[i]);
    }
    for (int c = 0; c < half; ++c) {  // the reflected columns either side
      for (int ch = 0; ch < 3; ++ch) {
        column[3 * c + ch] = sum[3 * source_col[c] + ch];
        column[3 * (cols + half + c) + ch] = sum[3 * source_col[cols + half + c] + ch];
      }
    }
    // Vectorised in 16 bits (k² · 255 + k² / 2 < 2^16): k is a constant, and so is the divisor.
    constexpr std::uint16_t kArea = k * k;
    for (int i = 0; i < width; ++i) {
      std::uint16_t total = kArea / 2;
      for (int j = 0; j < k; ++j) total = static_cast<std::uint16_t>(total + column[i + 3 * j]);
      row[i] = static_cast<std::uint8_t>(total / kArea);  // rounded to nearest; no ties: kArea is odd
    }
    use(r, row.data());
  }
}

}  // namespace

cv::Mat SkinMask(const cv::Mat& lab, const UserHeadConfig& config) {
  if (lab.type() != CV_8UC3) throw std::invalid_argument("SkinMask: the frame must be 8-bit Lab (CV_8UC3)");
  cv::Mat mask(lab.size(), CV_8UC1);
  // One table per thread, rebuilt (≈ 1 ms) only when the model or the threshold changes.
  thread_local std::unique_ptr<SkinTable> table;
  if (!table) table = std::make_unique<SkinTable>();
  if (!table->Matches(config.skin, config.max_distance_squared)) table->Build(config.skin, config.max_distance_squared);
  const int k = config.smoothing;
  const auto apply = [&](int r, const std::uint8_t* row) { table->ApplyRow(row, lab.cols, mask.ptr<std::uint8_t>(r)); };
  if (lab.rows >= k && lab.cols >= k) {
    switch (k) {
      case 3: BoxMeanRows<3>(lab, apply); return mask;
      case 5: BoxMeanRows<5>(lab, apply); return mask;
      case 7: BoxMeanRows<7>(lab, apply); return mask;
      case 9: BoxMeanRows<9>(lab, apply); return mask;
      default: break;
    }
  }
  cv::Mat smooth;
  if (k > 1) {
    cv::blur(lab, smooth, cv::Size(k, k));
  } else {
    smooth = lab;
  }
  for (int r = 0; r < smooth.rows; ++r) table->ApplyRow(smooth.ptr<std::uint8_t>(r), smooth.cols, mask.ptr<std::uint8_t>(r));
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
