// SimRip — cast shadows of a directional light: a height map seen from the light. Each texel
// of a grid across the light's direction holds how far toward the light the nearest casting
// surface above it stands, and which primitive that is. A point is in shadow where a texel
// over it holds another primitive higher toward the light; soft lights filter the test over a
// penumbra that widens with the distance to the caster (percentage-closer soft shadows).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "render/drawing.hpp"

namespace simrip::render {

//! Shadows are cast onto what stands at most this high over the table top, metres: the tokens,
//! the user's hand, the arm's hand. Higher up (the arm's upper links, the user's head) nothing
//! is shadowed.
inline constexpr double kHighestShadowReceiver = 0.35;

class ShadowMap {
 public:
  //! Texel edge, metres: a tenth of the smallest token, finer than a 640x480 head camera's
  //! pixel on the table.
  static constexpr double kTexelsPerMetre = 400.0;
  static constexpr double kTexel = 1.0 / kTexelsPerMetre;

  //! Makes this the map of the drawing's casting primitives under the light toward
  //! `toward_light_W` (unit length), over what `camera` can see of the table top and up to
  //! kHighestShadowReceiver above it; empty when nothing casts there. Reuses the storage of
  //! the map it was: a camera's map of every frame allocates nothing after the first.
  void Build(const Drawing& drawing, const Eigen::Vector3d& toward_light_W, const Camera& camera);

  //! The rotation taking W to the light's frame L: +z toward the light.
  const Eigen::Matrix3d& R_LW() const { return R_LW_; }

  //! The share of the light reaching the point whose light-frame coordinates are `p_L`, on the
  //! primitive numbered `own` (convex, so it never shadows itself where the light falls on it;
  //! any negative number for the floor): 1 fully lit, 0 in full shadow. `spread` is the tangent
  //! of Light's softness: the penumbra's half width per metre from the caster.
  double Lit(const Eigen::Vector3d& p_L, std::int32_t own, double spread) const;

 private:
  //! Tiles of this many texels a side hold the highest texel of themselves and their eight
  //! neighbours, so most points far from any caster are found lit in one read. A penumbra
  //! reaches at most a tile (2 cm) beyond its caster's footprint.
  static constexpr int kTile = 8;

  void Cast(const Primitive& primitive, std::int32_t id);
  //! Fills quad_top_ and the tiles from top_.
  void SummariseTops();
  //! 1 where texel (col, row) holds a caster other than `own` above `height` (with the bias).
  double Blocked(int col, int row, double height, std::int32_t own) const;
  double HardLit(double u, double v, double height, std::int32_t own) const;
  //! The highest caster within a tile of (u, v); -infinity off the map.
  double NearbyTop(double u, double v) const;

  Eigen::Matrix3d R_LW_;
  double u0_ = 0.0, v0_ = 0.0;  //!< the light-frame (x, y) of texel (0, 0)'s corner
  int cols_ = 0, rows_ = 0;
  std::vector<float> top_;        //!< per texel, the caster's height toward the light
  std::vector<std::int32_t> id_;  //!< per texel, which primitive it is
  std::vector<float> quad_top_;   //!< per texel, the highest of it and its right, lower and diagonal neighbours
  int tile_cols_ = 0, tile_rows_ = 0;
  std::vector<float> tile_own_;   //!< per tile, its highest texel
  std::vector<float> tile_top_;   //!< per tile, the highest texel of it and its neighbours
};

}  // namespace simrip::render
