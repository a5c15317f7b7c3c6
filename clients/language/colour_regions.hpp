// SimRip — colour words grounded as regions of the vision's colour space: "blue" is a region
// of it, where the objects the vision called blue lie. The regions are learned from what the
// vision reports — each object's measured RGB under the name vision gave it — not set by
// fixed thresholds: a Gaussian per word in chromaticity and brightness, and an object's
// membership of a word is that word's share of the likelihood among all learned words.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace simrip::language {

class ColourRegions {
 public:
  //! One report of the vision: `rgb` seen under the name `word`.
  void Learn(const std::string& word, const std::array<int, 3>& rgb);
  //! Whether any object was reported under `word`.
  bool Knows(const std::string& word) const;
  //! How well `rgb` belongs to `word`, in [0, 1]; 0 for a word never learned.
  double Membership(const std::string& word, const std::array<int, 3>& rgb) const;
  //! The learned word `rgb` belongs to best; empty when nothing was learned.
  std::string BestWord(const std::array<int, 3>& rgb) const;
  std::vector<std::string> Words() const;

 private:
  struct Region {
    std::vector<std::array<double, 3>> samples;
    std::array<double, 3> mean{};
    std::array<double, 3> variance{};
  };
  double Likelihood(const Region& region, const std::array<double, 3>& feature) const;

  std::map<std::string, Region> regions_;
};

}  // namespace simrip::language
