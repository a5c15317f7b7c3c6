// SimRip — the renderer's drawing: coloured primitives, an optional floor, background and light.
// Plain values only, so the ground-truth tabletop and the mental model can both describe
// what they hold without the renderer knowing either.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

namespace simrip::render {

using Rgb = std::array<std::uint8_t, 3>;  //!< red, green, blue: the order of world's Color::rgb

//! A ball; P names the primitive, so p_WP is its centre in W.
struct Sphere {
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

//! A cuboid centred on its frame P, edges along P's axes.
struct Box {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< full edge lengths along P's x, y, z
};

//! A capped cylinder centred on its frame P, its axis along P's z (as ODE's and the arm's links).
struct Cylinder {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  double radius = 0.0;
  double length = 0.0;  //!< full length along P's z
};

//! One solid of one colour. Zero-sized shapes are legal and never seen.
struct Primitive {
  std::variant<Sphere, Box, Cylinder> shape;
  Rgb color{};
  //! Whether it casts a shadow when the light casts shadows. Not the table: it shades only the
  //! floor far below it, and would make the shadow map cover the whole table.
  bool casts_shadow = true;
  //! Whether it shows the light's specular highlight: glossy plastic, not the matte table.
  bool glossy = false;
};

//! The horizontal plane z = this height in W, infinite, seen only from above.
struct Floor {
  double z = -0.75;
  Rgb color{};
};

//! A directional light: pixel = tint * (colour * (ambient + (1 - ambient) * lit * max(0, n · toward_light))
//! + white * lit * specular * (n · h)^shininess on glossy primitives), where `lit` is the share of
//! the light that no other primitive shadows (1 without shadows) and h is halfway between the
//! directions toward the light and toward the eye (Blinn-Phong). The background is lit by the
//! tint alone.
struct Light {
  Eigen::Vector3d toward_light_W = Eigen::Vector3d::UnitZ();  //!< any non-zero length
  double ambient = 0.3;                                       //!< in [0, 1]
  bool casts_shadows = false;
  //! The light's angular radius, radians, in [0, kMaxSoftness]: 0 gives hard shadow edges (a
  //! point-like sun), more a penumbra that widens with the distance from the shadow's caster.
  double softness = 0.0;
  double specular = 0.0;     //!< the highlight's peak, in [0, 1]: 0 draws none
  double shininess = 100.0;  //!< in [kMinShininess, kMaxShininess]: higher, a smaller highlight
  //! The light's colour: red, green and blue multipliers, each in [0, 1]; white by default.
  std::array<double, 3> tint{1.0, 1.0, 1.0};

  bool operator==(const Light&) const = default;
};

inline constexpr double kMaxSoftness = 0.2;  //!< 11°: a lamp half a metre across at 1.3 m
inline constexpr double kMinShininess = 1.0;
inline constexpr double kMaxShininess = 10000.0;

//! What to draw; a pixel's object index is its primitive's position in `primitives`.
struct Drawing {
  std::vector<Primitive> primitives;
  std::optional<Floor> floor;
  Rgb background{};  //!< pixels that see neither a primitive nor the floor
  Light light;
};

//! A primitive's bounding box: centred on the frame B (a sphere's axes are W's), half edge
//! lengths `half` along B's axes.
struct BoundingBox {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};
BoundingBox BoundsOf(const Primitive& primitive);

//! The table as a box whose top face is the plane z = 0, centred on W's origin (W: docs/ARCHITECTURE.md, section 5).
Primitive MakeTable(const Eigen::Vector3d& size, Rgb color);

}  // namespace simrip::render
