// SimRip — learned colour regions: Gaussians in (r, g chromaticity, brightness).
#include "clients/language/colour_regions.hpp"

#include <cmath>

namespace simrip::language {
namespace {

//! Chromaticity leaves out most of the lighting's brightness, which varies across the table.
std::array<double, 3> Feature(const std::array<int, 3>& rgb) {
  const double sum = rgb[0] + rgb[1] + rgb[2] + 1.0;
  return {rgb[0] / sum, rgb[1] / sum, sum / (3.0 * 255.0)};
}

//! The spread every region has at least, in feature units: a region learned from one object
//! still takes that object's neighbours in colour (camera noise, shading), weighted towards
//! chromaticity since brightness varies more with the light than with the paint.
constexpr std::array<double, 3> kPriorSpread = {0.03, 0.03, 0.15};

}  // namespace

void ColourRegions::Learn(const std::string& word, const std::array<int, 3>& rgb) {
  Region& region = regions_[word];
  region.samples.push_back(Feature(rgb));
  const double n = static_cast<double>(region.samples.size());
  for (std::size_t k = 0; k < 3; ++k) {
    double sum = 0.0;
    for (const auto& s : region.samples) sum += s[k];
    region.mean[k] = sum / n;
    double squares = 0.0;
    for (const auto& s : region.samples) squares += (s[k] - region.mean[k]) * (s[k] - region.mean[k]);
    region.variance[k] = squares / n + kPriorSpread[k] * kPriorSpread[k];
  }
}

bool ColourRegions::Knows(const std::string& word) const { return regions_.contains(word); }

double ColourRegions::Likelihood(const Region& region, const std::array<double, 3>& feature) const {
  double exponent = 0.0;
  double norm = 1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double d = feature[k] - region.mean[k];
    exponent += d * d / region.variance[k];
    norm *= std::sqrt(region.variance[k]);
  }
  return std::exp(-0.5 * exponent) / norm;
}

double ColourRegions::Membership(const std::string& word, const std::array<int, 3>& rgb) const {
  const auto region = regions_.find(word);
  if (region == regions_.end()) return 0.0;
  const std::array<double, 3> feature = Feature(rgb);
  double total = 0.0;
  for (const auto& [name, other] : regions_) total += Likelihood(other, feature);
  return total > 0.0 ? Likelihood(region->second, feature) / total : 0.0;
}

std::string ColourRegions::BestWord(const std::array<int, 3>& rgb) const {
  std::string best;
  double best_score = -1.0;
  for (const auto& [name, region] : regions_) {
    const double score = Membership(name, rgb);
    if (score > best_score) best_score = score, best = name;
  }
  return best;
}

std::vector<std::string> ColourRegions::Words() const {
  std::vector<std::string> words;
  for (const auto& [name, region] : regions_) words.push_back(name);
  return words;
}

}  // namespace simrip::language
