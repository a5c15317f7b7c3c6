// SimRip — the background as a few Gaussian colour models in Lab, after Hsiao, Mavridis and Roy
// (2003): not one Gaussian per pixel but one per large surface (the table top, the floor, the
// backdrop), so the model holds from any head pose and can be learned from ordinary frames with
// objects and the user's hand in them. A pixel is foreground when no background Gaussian
// explains its colour; a lookup table over quantised Lab makes that one read per pixel.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <opencv2/core.hpp>

#include "sensing/lab.hpp"

namespace simrip::sensing {

struct BackgroundColoursConfig {
  //! Learning samples one pixel per stride×stride block and, for finding the colour modes,
  //! that block's mean: 4 gives 19200 samples of a 640x480 frame and cuts the camera's noise
  //! 4 times for the mode search, while the Gaussians are fitted to the raw pixels Segment sees.
  int stride = 4;
  //! Learn pools the samples of the last this many frames, so frames taken at several head
  //! poses can together cover surfaces that one view shows too little of.
  int pooled_frames = 4;
  //! A colour mode is background only if, in some pooled frame, one 8-connected piece of it
  //! (on the block grid) covers at least this fraction of the frame: a surface, not many small
  //! things of one colour. Each token covers < 3% of a 640x480 frame, and four tokens share each
  //! colour, while the table, floor and backdrop each cover tens of percent of the views that
  //! show them.
  double min_fraction = 0.05;
  //! At most this many background Gaussians; the renderer's world has three large surfaces,
  //! a real room a few more.
  int max_gaussians = 6;
  //! Radius (8-bit Lab units) of the mean shift that finds each mode among the block means, and
  //! of the samples handed to its fit: wider than a flat surface's block-mean noise (≈ 1 unit)
  //! and a real table's gentle shading, narrower than the ≥ 25 units between the table and any
  //! token colour.
  double mode_radius = 12.0;
  //! The Gaussian's fit keeps only raw samples within this squared Mahalanobis distance, and
  //! re-fits, so a few object or edge pixels near the mode do not inflate its spread: the χ²
  //! bound with 3 degrees of freedom at 0.99 (the trimmed covariance is corrected for the cut).
  double trim_squared = 11.345;
  //! Added to each Gaussian's covariance diagonal, Lab units²: the 8-bit rounding, the lookup
  //! table's cells of 4 units (variance 4²/12 ≈ 1.3) and a sensor's noise, 1.5 units sd.
  double min_variance = 2.25;
  //! Foreground when the squared Mahalanobis distance to every background Gaussian exceeds this.
  //! Background pixels follow a χ² law with 3 degrees of freedom; 30 is exceeded with
  //! probability ≈ 1.4e-6, about one stray pixel per 640x480 frame, while the tokens sit tens
  //! of standard deviations from the table, floor and backdrop.
  double threshold_squared = 30.0;
  //! A background surface in shadow is its colour darkened: every channel scaled by one
  //! factor, the direct light taken away and the ambient left. With this set, colours that are
  //! a background colour times a factor in [shadow_min_ratio, 1) are background too, so a
  //! shadow is never an object, nor part of the object that casts it. Skin in shade can have
  //! a shadowed wooden table's colour; perception/vision.cpp tells the two apart by where
  //! they are, not by colour.
  bool shadows_are_background = true;
  //! 0.2: a room's ambient is rarely less than a fifth of its direct light.
  double shadow_min_ratio = 0.2;
  //! How far, in 8-bit RGB units, a shadowed colour may lie from the darkened background
  //! colour along the other two directions, at most: a sensor's noise (σ = 3 per channel puts
  //! 1 in 3000 shadow pixels beyond 12 units, 1 in 250000 beyond 15), the lookup table's cells
  //! (about 5 units of RGB) and the warmer or cooler tint of the ambient light, while every
  //! token colour lies 30 units or more away from the darkened table.
  double shadow_chroma_tolerance = 15.0;
};

//! One background colour: a Gaussian in 8-bit Lab (L, a, b).
struct BackgroundGaussian {
  cv::Vec3d mean;
  cv::Matx33d covariance;  //!< trimmed fit plus the variance floor
  cv::Matx33d inverse;     //!< of the covariance, for the Mahalanobis distance
  double fraction = 0.0;   //!< share of the pooled samples in its mode, in all its pieces
};

class BackgroundColours {
 public:
  //! Cells of the lookup table per Lab channel: 8-bit values quantised by 4.
  static constexpr int kCells = 64;

  //! Throws std::invalid_argument on a configuration out of range.
  explicit BackgroundColours(const BackgroundColoursConfig& config = {});

  //! Pools one frame's samples (8-bit Lab, CV_8UC3, any size; objects and skin may be in it)
  //! and re-fits the Gaussians and the lookup table from the pool (≈ 1.5 ms a 640x480 frame).
  //! Called now and then on ordinary frames, e.g. once the head settles at a new pose, this is
  //! the model's slow update and how it learns surfaces the first view did not show; there is
  //! no per-frame update, as the lookup table would have to be rebuilt. Deterministic: the same
  //! frames give bit-identical models. Throws std::invalid_argument on an empty frame, a wrong
  //! type, or one smaller than a sampling block.
  void Learn(const cv::Mat& lab);
  //! Whether some mode was large enough to be background.
  bool trained() const { return !gaussians_.empty(); }
  //! 255 where no background Gaussian explains the pixel, 0 elsewhere (CV_8UC1, lab's size).
  //! Throws std::logic_error before training, std::invalid_argument on a bad frame.
  void Segment(const cv::Mat& lab, cv::Mat& foreground) const;
  //! Whether one Lab colour is background: the lookup Segment makes per pixel.
  bool IsBackground(const cv::Vec3b& lab) const { return lookup_[Cell(lab)] == 0; }
  //! The squared Mahalanobis distance from `lab` to the nearest Gaussian, exactly (no cells).
  double Distance2(const cv::Vec3d& lab) const;

  const BackgroundColoursConfig& config() const { return config_; }
  int frames_learned() const { return frames_; }  //!< Learn calls so far
  //! The background colours, largest first.
  const std::vector<BackgroundGaussian>& gaussians() const { return gaussians_; }
  //! kCells³ bytes indexed by Cell(): 0 background, 255 foreground.
  const std::vector<std::uint8_t>& lookup() const { return lookup_; }
  static int Cell(const cv::Vec3b& lab) { return (lab[0] >> 2) << 12 | (lab[1] >> 2) << 6 | (lab[2] >> 2); }

 private:
  //! One frame's samples: per block, the raw pixel and the block's mean.
  struct Samples {
    int block_rows = 0, block_cols = 0;
    std::vector<cv::Vec3b> raw;
    std::vector<cv::Vec3f> mean;
  };

  void Fit();
  //! The largest share of one pooled frame that one connected piece of the `member` samples covers.
  double LargestPiece(const std::vector<std::uint8_t>& member) const;
  void BuildLookup();
  //! Sets to background the cells of each background colour in shadow.
  void MarkShadows();

  BackgroundColoursConfig config_;
  int frames_ = 0;
  std::deque<Samples> pool_;
  std::vector<BackgroundGaussian> gaussians_;
  std::vector<std::uint8_t> lookup_;
};

}  // namespace simrip::sensing
