// SimRip — the user's head from skin colour, the fallback issue 4 allows for a face detector:
// the simulated user is a skin-coloured sphere with no face for a Haar cascade to find.
//
// Three steps, as the paper's face detector plus projection:
//  1. Skin pixels. One Gaussian over 8-bit Lab, fitted to samples of a skin tone under the
//     whole range of Lambert shading (ambient to fully lit). Shading scales a surface's RGB, so
//     its Lab values lie along a line from dark to light; the fitted Gaussian is long along that
//     line and, with a noise floor added, narrow across it — which is what tells skin from the
//     table, whose hue is only ≈ 15° away (Lab hue 59° against 75°, ≈ 6 units of a at the same
//     L). The frame is box-filtered first, so the camera's pixel noise (σ ≈ 3 levels per RGB
//     channel, ≈ 2–3 Lab units) is cut five-fold before the per-pixel test. The default model
//     is fixed, fitted to the skin tone the simulator renders (a light skin tone, RGB 224, 172,
//     138); a real robot fits one to pixels of its user's face with FitSkinModel.
//  2. The head among the skin regions. The hand is skin too, so a region is the head only if it
//     is round (its area fills most of its minimum enclosing circle: a disc ≈ 0.9–1 once
//     pixelated, a box's silhouette ≤ 0.83 — 0.64 for a square, 0.61 for the hand's 11 × 8 cm
//     outline), head-sized once scaled to metres at the depth where its ray meets the surface
//     below, and held high enough over the table. The largest such region wins. A hand held
//     in front of the face merges with it into one region that is not round: that frame has
//     no head, and the world keeps its last estimate.
//  3. Projection. The ray through the region's centroid (the image of a sphere's centre, to a
//     pixel or two off the optical axis) from the camera pose X_WC meets a surface the user's
//     head is assumed to lie on, as the paper's sphere around the table. The default surface is
//     a cylinder about W's y axis through the table's centre, of radius √(0.75² + 0.35²): the
//     far side's seats lie on the line x = 0.75, z = 0.35 along the table's length, and that
//     whole line lies on this cylinder, whereas a sphere about the table passes through only one
//     seat (a seat 0.3 m along would be ≈ 6 cm off a sphere through the middle one).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "render/camera.hpp"
#include "sensing/regions.hpp"

namespace simrip::sensing {

//! A Gaussian colour model over 8-bit Lab.
struct SkinModel {
  cv::Vec3d mean;
  cv::Matx33d inverse_covariance;
  //! Squared Mahalanobis distance of `lab` from the mean.
  double DistanceSquared(const cv::Vec3d& lab) const;
};

//! Mean and covariance of `samples` (8-bit Lab), the covariance widened by noise_sd² on every
//! channel: the sensor noise a real pixel adds to the samples' spread. Throws
//! std::invalid_argument with fewer than two samples or a non-positive noise_sd.
SkinModel FitSkinModel(const std::vector<cv::Vec3d>& samples, double noise_sd);

//! The model of one surface colour under Lambert shading: `rgb` scaled by every intensity from
//! min_intensity to 1 (the renderer's ambient to fully lit) in 8-bit steps, in Lab, fitted with
//! FitSkinModel. Throws std::invalid_argument unless 0 < min_intensity < 1.
SkinModel ShadedColourModel(const std::array<std::uint8_t, 3>& rgb, double min_intensity, double noise_sd);

//! The default: the simulator's skin tone shaded from its ambient 0.35, with a floor of 0.75
//! Lab units: the 5 × 5 box filter leaves ≈ 0.55 of pixel noise per channel and Lab's bend
//! along the shading line ≈ 0.4, so skin pixels stay well inside the threshold, while the lit
//! table (Lab 143, 134, 149), ≈ 6 units across the line, lies at a squared distance of ≈ 46.
SkinModel DefaultSkinModel();

//! The surface the head is assumed to lie on: a sphere about `centre` if `axis` is zero, else a
//! cylinder about the line through `centre` along the unit vector `axis`.
struct HeadSurface {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  //!< in W: the table top's centre
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   //!< along the table's length
  double radius = std::hypot(0.75, 0.35);            //!< ≈ 0.828: the far side's seats
};

//! Where the ray from eye_W along direction_W leaves the surface: the farther crossing ahead
//! of the eye, since the user sits across the table from the camera (from inside the surface
//! it is the only one ahead). None if the ray misses the surface or it lies behind the eye.
std::optional<Eigen::Vector3d> RayOnSurface(const HeadSurface& surface, const Eigen::Vector3d& eye_W,
                                            const Eigen::Vector3d& direction_W);

struct UserHeadConfig {
  SkinModel skin = DefaultSkinModel();
  //! Side of the box filter over the Lab frame before the skin test, pixels: noise falls by
  //! this factor; the head's outline, 40–60 px across at 1–1.3 m, moves by under half of it.
  int smoothing = 5;
  //! Skin when the squared Mahalanobis distance is below this: χ² with 3 degrees of freedom
  //! exceeds 16 with probability 0.001.
  double max_distance_squared = 16.0;
  //! Skin regions smaller than this are dropped before the head rules, pixels: a head at 2 m
  //! still covers ≈ 2700 px at the head camera's focal length (586 px), while the filter's
  //! blend of the table's edge with a dark backdrop looks like shaded skin along a pixel or
  //! two of the edge only.
  int min_area = 300;
  //! A head's area fills at least this fraction of its minimum enclosing circle (a pixelated
  //! disc ≈ 0.9–1; any box's silhouette ≤ 0.83, the hand's ≈ 0.6; a head cut in half by the
  //! image border 0.5, rightly refused: its centroid is not the head's).
  double min_circle_fill = 0.85;
  //! Diameter of the disc of the region's area, at the depth where its ray meets the surface,
  //! metres. The simulated head is 0.2 m across; the hand, ≈ 0.1 m, is nearer than the
  //! surface, so scaled up by the depth ratio (≈ 0.15 m at rest, under the floor), and a
  //! skin-coloured ball on the table is smaller still.
  double min_diameter = 0.16;
  double max_diameter = 0.32;
  //! The head's centre, as projected, at least this far above the table top (z = 0 in W),
  //! metres: a seated user's head is ≥ 0.25 m up; the hand's ray, aimed at the table, meets
  //! the surface near the table's height.
  double min_height = 0.15;
  HeadSurface surface;
};

//! The user's head, as seen in one frame.
struct UserHead {
  Eigen::Vector3d p_W;      //!< its centre, in W
  double diameter = 0.0;    //!< metres, from the region's area at that depth
  double circle_fill = 0.0; //!< area over the minimum enclosing circle's
  Region region;            //!< in the image
};

//! 255 where the box-filtered Lab frame is skin, 0 elsewhere (CV_8UC1). Throws
//! std::invalid_argument unless `lab` is CV_8UC3.
cv::Mat SkinMask(const cv::Mat& lab, const UserHeadConfig& config = {});

//! Every skin region that passes min_area and projects onto the surface, with its features,
//! before the head rules: for tests and tuning.
std::vector<UserHead> SkinCandidates(const cv::Mat& lab, const render::Intrinsics& intrinsics,
                                     const Eigen::Isometry3d& X_WC, const UserHeadConfig& config = {});

//! The same from a skin mask already made; `labels` receives its label image (CV_32SC1).
std::vector<UserHead> SkinCandidatesInMask(const cv::Mat& mask, const render::Intrinsics& intrinsics,
                                           const Eigen::Isometry3d& X_WC, const UserHeadConfig& config,
                                           cv::Mat& labels);

//! True if a candidate passes the roundness, size and height rules.
bool LooksLikeHead(const UserHead& candidate, const UserHeadConfig& config = {});

//! The user's head in an 8-bit Lab frame taken from camera pose X_WC (forward kinematics of
//! the sensed joint angles): the largest candidate that looks like a head; none if no skin
//! region does. Throws std::invalid_argument on a frame of the wrong type or size.
std::optional<UserHead> FindUserHead(const cv::Mat& lab, const render::Intrinsics& intrinsics,
                                     const Eigen::Isometry3d& X_WC, const UserHeadConfig& config = {});

}  // namespace simrip::sensing
