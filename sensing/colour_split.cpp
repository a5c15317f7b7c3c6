// SimRip — colour splitting: Otsu's threshold over a region's hues, measured from where the
// hue circle is emptiest, each side a part, and each part cut again while it can be.
#include "sensing/colour_split.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <cmath>
#include <numbers>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

constexpr int kHueBins = 360;

//! A pixel of a region that has a hue, degrees in [0, 360).
struct HuePixel {
  cv::Point at;
  double hue = 0.0;
};

//! Calls `visit(column, row, a, b, chroma²)` for the region's pixels of at least `min_chroma`
//! (a and b centred on grey), every `column_step`th column.
template <typename Visit>
void ForEachChromaticPixel(const cv::Mat& lab, const cv::Mat& labels, const Region& region, double min_chroma,
                           int column_step, Visit visit) {
  const double min_chroma_sq = min_chroma * min_chroma;
  for (int row = region.box.y; row < region.box.y + region.box.height; ++row) {
    const auto* colour = lab.ptr<cv::Vec3b>(row);
    const int* label = labels.ptr<int>(row);
    for (int col = region.box.x; col < region.box.x + region.box.width; col += column_step) {
      if (label[col] != region.label) continue;
      const double a = colour[col][1] - 128.0, b = colour[col][2] - 128.0;
      const double chroma_sq = a * a + b * b;
      if (chroma_sq >= min_chroma_sq) visit(col, row, a, b, chroma_sq);
    }
  }
}

std::vector<HuePixel> ChromaticPixels(const cv::Mat& lab, const cv::Mat& labels, const Region& region,
                                      double min_chroma) {
  std::vector<HuePixel> pixels;
  ForEachChromaticPixel(lab, labels, region, min_chroma, 1, [&](int col, int row, double a, double b, double) {
    const double hue = std::atan2(b, a) * 180.0 / std::numbers::pi;
    pixels.push_back({{col, row}, hue < 0.0 ? hue + 360.0 : hue});
  });
  return pixels;
}

//! Whether the region's chromatic pixels may hold more than one hue: the circular spread of
//! their hues (from the mean of their unit chroma vectors) is above `max_spread` degrees. One
//! token's faces, darker or lighter, keep its hue. Every other column, and a square root a
//! pixel rather than an arctangent: cheap, for the many regions that hold one colour.
bool MayHoldTwoHues(const cv::Mat& lab, const cv::Mat& labels, const Region& region, double min_chroma,
                    double max_spread) {
  double n = 0.0, sum_a = 0.0, sum_b = 0.0;
  ForEachChromaticPixel(lab, labels, region, min_chroma, 2, [&](int, int, double a, double b, double chroma_sq) {
    const double inverse = 1.0 / std::sqrt(chroma_sq);
    n += 1.0;
    sum_a += a * inverse;
    sum_b += b * inverse;
  });
  if (n == 0.0) return false;
  const double resultant = std::min(1.0, std::hypot(sum_a, sum_b) / n);
  if (resultant <= 0.0) return true;
  return std::sqrt(-2.0 * std::log(resultant)) * 180.0 / std::numbers::pi > max_spread;
}

//! The middle of the longest run of empty 1° bins of the hue circle: hues measured from there
//! (0 to 360) put no colour across the wrap.
double EmptiestHue(const std::vector<HuePixel>& pixels) {
  std::vector<int> count(kHueBins, 0);
  for (const HuePixel& p : pixels) ++count[std::min(kHueBins - 1, static_cast<int>(p.hue))];
  int best_start = 0, best_length = -1;
  for (int start = 0; start < kHueBins; ++start) {
    if (count[start] != 0 || count[(start + kHueBins - 1) % kHueBins] == 0) continue;  // runs begin after a full bin
    int length = 0;
    while (length < kHueBins && count[(start + length) % kHueBins] == 0) ++length;
    if (length > best_length) {
      best_length = length;
      best_start = start;
    }
  }
  return best_length < 0 ? 0.0 : best_start + best_length / 2.0;
}

struct Moments {
  double n = 0.0, sum = 0.0, sum_sq = 0.0;
  void Add(double x) {
    n += 1.0;
    sum += x;
    sum_sq += x * x;
  }
  double mean() const { return sum / n; }
  double sd() const { return std::sqrt(std::max(0.0, sum_sq / n - mean() * mean())); }
};

//! Each pixel's side of the cut (true: the upper hues), if the hues fall into two classes far
//! enough apart to be two colours.
std::optional<std::vector<bool>> HueCut(const std::vector<HuePixel>& pixels, int min_area,
                                        const ColourSplitConfig& config) {
  const double origin = EmptiestHue(pixels);
  cv::Mat levels(1, static_cast<int>(pixels.size()), CV_8UC1);
  std::vector<double> from_origin(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    from_origin[i] = std::fmod(pixels[i].hue - origin + 720.0, 360.0);
    levels.at<std::uint8_t>(static_cast<int>(i)) = cv::saturate_cast<std::uint8_t>(from_origin[i] * 255.0 / 360.0);
  }
  cv::Mat unused;
  const double threshold = cv::threshold(levels, unused, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<bool> upper(pixels.size());
  Moments low, high;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    upper[i] = levels.at<std::uint8_t>(static_cast<int>(i)) > threshold;
    (upper[i] ? high : low).Add(from_origin[i]);
  }
  const double gap = high.mean() - low.mean();
  if (low.n < min_area || high.n < min_area) return std::nullopt;
  if (gap < config.min_hue_gap || gap < config.min_separation * std::max(low.sd(), high.sd())) return std::nullopt;
  return upper;
}

class Splitter {
 public:
  Splitter(const cv::Mat& lab, cv::Mat& labels, int min_area, const ColourSplitConfig& config)
      : lab_(lab), labels_(labels), min_area_(min_area), config_(config) {}

  void Split(const Region& region, int depth, std::vector<Region>& out) {
    if (depth >= config_.max_depth || region.area < 2 * min_area_ ||
        !MayHoldTwoHues(lab_, labels_, region, config_.min_chroma, config_.max_one_hue_spread)) {
      out.push_back(region);
      return;
    }
    const auto pixels = ChromaticPixels(lab_, labels_, region, config_.min_chroma);
    const auto cut = pixels.size() >= 2u * static_cast<std::size_t>(min_area_) ? HueCut(pixels, min_area_, config_)
                                                                                 : std::nullopt;
    if (!cut) {
      out.push_back(region);
      return;
    }
    // Each side is one part, however many pieces the other's pixels leave of it (a pile's
    // lower token seen either side of the upper).
    std::array<std::vector<cv::Point>, 2> sides;
    for (std::size_t i = 0; i < pixels.size(); ++i) sides[(*cut)[i] ? 1 : 0].push_back(pixels[i].at);
    const int first_label = NextLabels(2);
    cv::Mat(labels_, region.box).setTo(0, cv::Mat(labels_, region.box) == region.label);
    for (int side = 0; side < 2; ++side) {
      Region part = PartOf(sides[side], first_label + side);
      part.cut_from = region.cut_from != 0 ? region.cut_from : region.label;
      Split(part, depth + 1, out);
    }
  }

 private:
  //! The part made of `pixels`, labelled `label` in labels_.
  Region PartOf(const std::vector<cv::Point>& pixels, int label) {
    cv::Point2d sum(0.0, 0.0);
    for (const cv::Point& p : pixels) {
      labels_.at<int>(p) = label;
      sum += cv::Point2d(p);
    }
    Region part;
    part.label = label;
    part.area = static_cast<int>(pixels.size());
    part.box = cv::boundingRect(pixels);
    part.centroid = sum / static_cast<double>(pixels.size());
    return part;
  }

  //! `count` labels used nowhere in labels_ yet (found once: a frame with nothing to cut pays nothing).
  int NextLabels(int count) {
    if (!next_label_) {
      double most = 0.0;
      cv::minMaxLoc(labels_, nullptr, &most);
      next_label_ = static_cast<int>(most) + 1;
    }
    const int first = *next_label_;
    *next_label_ += count;
    return first;
  }

  const cv::Mat& lab_;
  cv::Mat& labels_;
  const int min_area_;
  const ColourSplitConfig& config_;
  std::optional<int> next_label_;
};

}  // namespace

std::vector<Region> SplitByColour(const cv::Mat& lab, cv::Mat& labels, const std::vector<Region>& regions,
                                  int min_area, const ColourSplitConfig& config) {
  if (lab.type() != CV_8UC3 || labels.type() != CV_32SC1 || lab.size() != labels.size()) {
    throw std::invalid_argument("SplitByColour: needs an 8-bit Lab frame and its CV_32S label image of one size");
  }
  Splitter splitter(lab, labels, min_area, config);
  std::vector<Region> out;
  for (const Region& region : regions) splitter.Split(region, 0, out);
  return out;
}

}  // namespace simrip::sensing
