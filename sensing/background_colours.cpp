// SimRip — the background's Gaussian colour models in Lab: modes of the block means by a
// histogram peak and a mean shift, kept when one connected piece of them is large, trimmed
// Gaussian fits to the raw pixels, a lookup table.
#include "sensing/background_colours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sensing/lab.hpp"

namespace simrip::sensing {
namespace {

constexpr int kBinShift = 3;  //!< histogram bins of 8 Lab units: a flat surface's block means fill one or two
constexpr int kBins = 256 >> kBinShift;
constexpr int kMaxShiftSteps = 20;
//! Variance of rounding to integers: no 8-bit channel is legitimately tighter, and a constant
//! colour's zero covariance stays invertible while it is trimmed.
constexpr double kRoundingVariance = 1.0 / 12.0;

//! χ² cumulative distribution with 3 and 5 degrees of freedom (closed forms for odd degrees).
double ChiSquare3(double x) {
  return std::erf(std::sqrt(x / 2.0)) - std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-x / 2.0);
}
double ChiSquare5(double x) { return ChiSquare3(x) - std::pow(x / 2.0, 1.5) * std::exp(-x / 2.0) / std::tgamma(2.5); }

double Mahalanobis2(const cv::Vec3d& d, const cv::Matx33d& inverse) { return d.dot(inverse * d); }

//! The BGR colour at the centre of every lookup cell, in Cell() order: made once.
const std::vector<cv::Vec3f>& CellColours() {
  static const std::vector<cv::Vec3f> colours = [] {
    constexpr int n = BackgroundColours::kCells;
    cv::Mat lab(n * n * n, 1, CV_8UC3);
    for (int i = 0; i < n * n * n; ++i) {
      lab.at<cv::Vec3b>(i) = cv::Vec3b(static_cast<std::uint8_t>(4 * (i >> 12) + 2),
                                       static_cast<std::uint8_t>(4 * ((i >> 6) & (n - 1)) + 2),
                                       static_cast<std::uint8_t>(4 * (i & (n - 1)) + 2));
    }
    cv::Mat bgr;
    cv::cvtColor(lab, bgr, cv::COLOR_Lab2BGR);
    std::vector<cv::Vec3f> out(static_cast<std::size_t>(n) * n * n);
    for (int i = 0; i < n * n * n; ++i) out[i] = bgr.at<cv::Vec3b>(i);
    return out;
  }();
  return colours;
}

//! Mean and covariance of the samples whose `keep` is set; false when there are fewer than 2.
bool Moments(const std::vector<cv::Vec3d>& x, const std::vector<std::uint8_t>& keep, cv::Vec3d& mean,
             cv::Matx33d& covariance) {
  std::size_t n = 0;
  cv::Vec3d sum(0, 0, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (keep[i] == 0) continue;
    sum += x[i];
    ++n;
  }
  if (n < 2) return false;
  mean = sum / static_cast<double>(n);
  covariance = cv::Matx33d::zeros();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (keep[i] == 0) continue;
    const cv::Vec3d d = x[i] - mean;
    covariance += d * d.t();
  }
  covariance *= 1.0 / static_cast<double>(n - 1);
  return true;
}

//! The histogram bin of a block mean.
int BinOf(const cv::Vec3d& x) {
  const auto q = [](double v) { return std::clamp(static_cast<int>(v) >> kBinShift, 0, kBins - 1); };
  return (q(x[0]) * kBins + q(x[1])) * kBins + q(x[2]);
}

//! Mean shift from the centre of bin `peak` over the samples not yet taken, within radius² `r2`.
cv::Vec3d ShiftToMode(const std::vector<cv::Vec3d>& mean, const std::vector<std::uint8_t>& taken, int peak, double r2) {
  const double w = 1 << kBinShift;
  cv::Vec3d centre((peak / kBins / kBins + 0.5) * w, (peak / kBins % kBins + 0.5) * w, (peak % kBins + 0.5) * w);
  for (int step = 0; step < kMaxShiftSteps; ++step) {
    cv::Vec3d sum(0, 0, 0);
    std::size_t count = 0;
    for (std::size_t i = 0; i < mean.size(); ++i) {
      if (taken[i] != 0) continue;
      const cv::Vec3d d = mean[i] - centre;
      if (d.dot(d) <= r2) {
        sum += mean[i];
        ++count;
      }
    }
    if (count == 0) break;
    const cv::Vec3d next = sum / static_cast<double>(count);
    const cv::Vec3d shift = next - centre;
    centre = next;
    if (shift.dot(shift) < 0.01) break;
  }
  return centre;
}

//! Trimmed fit to the raw pixels of a mode's `members`: object and edge pixels whose block mean
//! fell near the mode sit far out in the raw spread and are cut (beyond Mahalanobis² `trim`),
//! then the cut is corrected for by `consistency`. False when too few pixels are left to fit.
bool TrimmedFit(const std::vector<cv::Vec3d>& raw, const std::vector<std::uint8_t>& member, std::size_t members,
                double trim, double consistency, BackgroundGaussian& g) {
  if (!Moments(raw, member, g.mean, g.covariance)) return false;
  std::vector<std::uint8_t> kept(raw.size(), 0);
  std::size_t last = members;
  for (int pass = 0; pass < 10; ++pass) {
    const cv::Matx33d inverse = (g.covariance + cv::Matx33d::eye() * kRoundingVariance).inv(cv::DECOMP_CHOLESKY);
    std::size_t count = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      kept[i] = member[i] != 0 && Mahalanobis2(raw[i] - g.mean, inverse) <= trim;
      count += kept[i];
    }
    cv::Vec3d m;
    cv::Matx33d c;
    if (!Moments(raw, kept, m, c)) break;
    g.mean = m;
    g.covariance = c * consistency;
    if (count == last) break;
    last = count;
  }
  return true;
}

}  // namespace

BackgroundColours::BackgroundColours(const BackgroundColoursConfig& config) : config_(config) {
  if (config.stride < 1 || config.pooled_frames < 1 || config.max_gaussians < 1) {
    throw std::invalid_argument("BackgroundColours: stride, pooled frames and Gaussians must be at least 1");
  }
  if (!(config.min_fraction > 0.0 && config.min_fraction <= 1.0)) {
    throw std::invalid_argument("BackgroundColours: the minimum fraction must be in (0, 1]");
  }
  if (!(config.mode_radius > 0.0) || !(config.trim_squared > 0.0) || !(config.min_variance > 0.0) ||
      !(config.threshold_squared > 0.0)) {
    throw std::invalid_argument("BackgroundColours: the radius, bounds and variance floor must be positive");
  }
  if (!(config.shadow_min_ratio > 0.0 && config.shadow_min_ratio < 1.0) || !(config.shadow_chroma_tolerance >= 0.0)) {
    throw std::invalid_argument("BackgroundColours: the shadow ratio must be in (0, 1), its tolerance not negative");
  }
}

void BackgroundColours::Learn(const cv::Mat& lab) {
  if (lab.empty() || lab.type() != CV_8UC3) {
    throw std::invalid_argument("BackgroundColours: frames must be non-empty 8-bit Lab (CV_8UC3)");
  }
  const int s = config_.stride;
  if (lab.rows < s || lab.cols < s) throw std::invalid_argument("BackgroundColours: the frame is smaller than a block");
  const int block_rows = lab.rows / s, block_cols = lab.cols / s;
  Samples samples;
  samples.block_rows = block_rows;
  samples.block_cols = block_cols;
  samples.raw.reserve(static_cast<std::size_t>(block_rows) * block_cols);
  samples.mean.reserve(samples.raw.capacity());
  std::vector<cv::Vec3i> sums(static_cast<std::size_t>(block_cols));
  const float inv_area = 1.0f / static_cast<float>(s * s);
  for (int br = 0; br < block_rows; ++br) {
    std::fill(sums.begin(), sums.end(), cv::Vec3i(0, 0, 0));
    for (int r = br * s; r < (br + 1) * s; ++r) {
      const auto* x = lab.ptr<cv::Vec3b>(r);
      for (int bc = 0; bc < block_cols; ++bc) {
        for (int c = bc * s; c < (bc + 1) * s; ++c) sums[bc] += cv::Vec3i(x[c][0], x[c][1], x[c][2]);
      }
    }
    const auto* centre_row = lab.ptr<cv::Vec3b>(br * s + s / 2);
    for (int bc = 0; bc < block_cols; ++bc) {
      samples.raw.push_back(centre_row[bc * s + s / 2]);
      samples.mean.emplace_back(sums[bc][0] * inv_area, sums[bc][1] * inv_area, sums[bc][2] * inv_area);
    }
  }
  pool_.push_back(std::move(samples));
  while (static_cast<int>(pool_.size()) > config_.pooled_frames) pool_.pop_front();
  ++frames_;
  Fit();
  BuildLookup();
}

void BackgroundColours::Fit() {
  std::vector<cv::Vec3d> raw, mean;
  for (const Samples& frame : pool_) {
    for (const cv::Vec3b& x : frame.raw) raw.emplace_back(x[0], x[1], x[2]);
    for (const cv::Vec3f& x : frame.mean) mean.emplace_back(x[0], x[1], x[2]);
  }
  const std::size_t n = raw.size();
  // No mode holding fewer samples than a piece of the smallest frame can be a surface.
  std::size_t smallest = n;
  for (const Samples& frame : pool_) smallest = std::min(smallest, frame.raw.size());
  const auto need = static_cast<std::size_t>(std::ceil(config_.min_fraction * static_cast<double>(smallest)));
  const double r2 = config_.mode_radius * config_.mode_radius;
  // A trimmed sample's covariance shrinks by F5(c)/F3(c) for a Gaussian cut at χ²₃ = c.
  const double consistency = ChiSquare3(config_.trim_squared) / ChiSquare5(config_.trim_squared);
  const cv::Matx33d floor = cv::Matx33d::eye() * config_.min_variance;

  std::vector<std::uint8_t> taken(n, 0), member(n, 0);
  std::vector<int> histogram(static_cast<std::size_t>(kBins) * kBins * kBins);
  std::size_t left = n;
  gaussians_.clear();
  // Modes in order of their histogram peak; small ones (objects, skin, edges) are taken out and
  // dropped, so a later search cannot land on them again. Each search takes at least one bin.
  for (int search = 0; search < 8 * config_.max_gaussians && left >= need && left > 0 &&
                       static_cast<int>(gaussians_.size()) < config_.max_gaussians;
       ++search) {
    std::ranges::fill(histogram, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (taken[i] == 0) ++histogram[BinOf(mean[i])];
    }
    const auto peak = static_cast<int>(std::ranges::max_element(histogram) - histogram.begin());
    const cv::Vec3d centre = ShiftToMode(mean, taken, peak, r2);
    std::size_t members = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Vec3d d = mean[i] - centre;
      member[i] = taken[i] == 0 && (d.dot(d) <= r2 || BinOf(mean[i]) == peak);
      members += member[i];
      taken[i] |= member[i];
    }
    left -= members;
    if (members < need || LargestPiece(member) < config_.min_fraction) continue;

    BackgroundGaussian g;
    if (!TrimmedFit(raw, member, members, config_.trim_squared, consistency, g)) continue;
    g.covariance += floor;
    g.inverse = g.covariance.inv(cv::DECOMP_CHOLESKY);
    g.fraction = static_cast<double>(members) / static_cast<double>(n);
    gaussians_.push_back(g);
  }
  std::ranges::stable_sort(gaussians_, [](const BackgroundGaussian& a, const BackgroundGaussian& b) {
    return a.fraction > b.fraction;
  });
}

double BackgroundColours::LargestPiece(const std::vector<std::uint8_t>& member) const {
  double largest = 0.0;
  std::size_t offset = 0;
  cv::Mat labels, stats, centroids;
  for (const Samples& frame : pool_) {
    cv::Mat mask(frame.block_rows, frame.block_cols, CV_8UC1);
    std::copy_n(member.begin() + static_cast<std::ptrdiff_t>(offset), frame.raw.size(), mask.ptr<std::uint8_t>());
    offset += frame.raw.size();
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
      largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA) / static_cast<double>(frame.raw.size()));
    }
  }
  return largest;
}

void BackgroundColours::BuildLookup() {
  lookup_.assign(static_cast<std::size_t>(kCells) * kCells * kCells, 255);
  const double t = config_.threshold_squared;
  for (const BackgroundGaussian& g : gaussians_) {
    // Only the cells inside the bound's box can hold it: the ellipsoid's half-width along
    // channel k is sqrt(t Σkk).
    std::array<int, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      const double h = std::sqrt(t * g.covariance(k, k));
      lo[k] = std::clamp(static_cast<int>(std::floor((g.mean[k] - h) / 4.0)), 0, kCells - 1);
      hi[k] = std::clamp(static_cast<int>(std::floor((g.mean[k] + h) / 4.0)), 0, kCells - 1);
    }
    for (int l = lo[0]; l <= hi[0]; ++l) {
      for (int a = lo[1]; a <= hi[1]; ++a) {
        for (int b = lo[2]; b <= hi[2]; ++b) {
          // The cell of values 4q..4q+3 is judged at its centre.
          const cv::Vec3d d(4.0 * l + 1.5 - g.mean[0], 4.0 * a + 1.5 - g.mean[1], 4.0 * b + 1.5 - g.mean[2]);
          if (Mahalanobis2(d, g.inverse) <= t) lookup_[(static_cast<std::size_t>(l) * kCells + a) * kCells + b] = 0;
        }
      }
    }
  }
  if (config_.shadows_are_background) MarkShadows();
}

void BackgroundColours::MarkShadows() {
  const std::vector<cv::Vec3f>& cells = CellColours();
  const double tolerance2 = config_.shadow_chroma_tolerance * config_.shadow_chroma_tolerance;
  for (const BackgroundGaussian& g : gaussians_) {
    const cv::Vec3f lit = BgrOfLab(g.mean);
    const double lit2 = lit.dot(lit);
    if (!(lit2 > 0.0)) continue;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (lookup_[i] == 0) continue;
      const cv::Vec3f& c = cells[i];
      // The factor that darkens the surface's colour nearest to this one, and what is left.
      const double ratio = c.dot(lit) / lit2;
      if (ratio < config_.shadow_min_ratio || ratio >= 1.0) continue;
      const cv::Vec3f rest = c - static_cast<float>(ratio) * lit;
      if (rest.dot(rest) <= tolerance2) lookup_[i] = 0;
    }
  }
}

double BackgroundColours::Distance2(const cv::Vec3d& lab) const {
  double best = INFINITY;
  for (const BackgroundGaussian& g : gaussians_) best = std::min(best, Mahalanobis2(lab - g.mean, g.inverse));
  return best;
}

void BackgroundColours::Segment(const cv::Mat& lab, cv::Mat& out) const {
  if (!trained()) throw std::logic_error("BackgroundColours: segment before a background was learned");
  if (lab.empty() || lab.type() != CV_8UC3) {
    throw std::invalid_argument("BackgroundColours: frames must be non-empty 8-bit Lab (CV_8UC3)");
  }
  out.create(lab.size(), CV_8UC1);
  int rows = lab.rows, cols = lab.cols;
  if (lab.isContinuous() && out.isContinuous()) {
    cols *= rows;
    rows = 1;
  }
  const std::uint8_t* lut = lookup_.data();
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* x = lab.ptr<std::uint8_t>(r);
    std::uint8_t* row = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < cols; ++c, x += 3) row[c] = lut[(x[0] >> 2) << 12 | (x[1] >> 2) << 6 | (x[2] >> 2)];
  }
}

}  // namespace simrip::sensing
