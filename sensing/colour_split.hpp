// SimRip — regions of two or more object colours split into one region per colour. Tokens
// that touch in the image (one on another, one in front of another) make one connected
// foreground region; its centroid and area then belong to neither. The tokens' colours differ
// in hue, which Lambert shading keeps (a face turned from the light is darker and less
// saturated, not another hue), so a region whose chromatic pixels fall into hue classes far
// apart is cut along them. Pixels too grey to have a hue (the arm, a rim blending into the
// table) go with no part once a region is cut.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "sensing/regions.hpp"

namespace simrip::sensing {

struct ColourSplitConfig {
  //! A pixel has a hue worth reading from this chroma up, 8-bit Lab units: the token colours
  //! have 75–95, still above 35 on a face at half the light; the table has 24, the arm under 5.
  double min_chroma = 30.0;
  //! Two hue classes this far apart, degrees, are two colours: blue and purple, the closest
  //! token colours, lie 19° apart; one token's faces and rim stay within a few degrees.
  double min_hue_gap = 12.0;
  //! ... and apart by this many times the larger class's spread, so a continuous run of hues
  //! (a rim's blend) is not cut in two.
  double min_separation = 3.0;
  //! Regions whose hues spread less than this (circular standard deviation, degrees) hold one
  //! colour and are not looked at further: one token spreads 1–2° (its rim blending into the
  //! table a little more); blue and purple, the closest pair, 19° apart, spread 9° in equal
  //! shares and 4° when one has a twentieth of the pixels.
  double max_one_hue_spread = 3.0;
  //! A part may be cut again, this many times in all: three tokens in a pile.
  int max_depth = 2;
};

//! `regions` with every region of several colours replaced by its parts, one per colour (its
//! pixels need not touch: a pile's lower token shows either side of the upper) and each of at
//! least `min_area` pixels, as FindRegions keeps; in the order found; `labels` is rewritten to match: new labels above every label in it, 0
//! for the pixels no part kept. Throws std::invalid_argument unless `lab` is CV_8UC3 and
//! `labels` CV_32SC1 of its size.
std::vector<Region> SplitByColour(const cv::Mat& lab, cv::Mat& labels, const std::vector<Region>& regions,
                                  int min_area, const ColourSplitConfig& config = {});

}  // namespace simrip::sensing
