// SimRip — the light's height map: casters rasterised row by row over their footprints.
#include "render/shadow_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/intersect.hpp"

namespace simrip::render {
namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

//! A point counts as shadowed only by a caster this much higher toward the light, metres: more
//! than a texel's slope on a receiver facing the light at a grazing 70°, so a surface resting
//! on another is not shadowed by it where they touch.
constexpr double kBias = 0.002;

//! The map covers at most this far across the light each way from its casters' middle,
//! metres: a table and the person across it.
constexpr double kMaxHalfExtent = 2.0;

//! Penumbra filters sample a square grid of this many points a side.
constexpr int kSamples = 5;

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double a, double b) {
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  bool empty() const { return !(lo <= hi); }
};

//! Where the line y = `y` crosses the disc of `radius` about `c`.
void AddDisc(const Eigen::Vector2d& c, double radius, double y, Interval& out) {
  const double dy = y - c.y();
  if (std::abs(dy) > radius) return;
  const double half = std::sqrt(radius * radius - dy * dy);
  out.Add(c.x() - half, c.x() + half);
}

//! Where the line y = `y` crosses the points within `radius` of the segment a–b (a stadium).
Interval StadiumRow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius, double y) {
  Interval row;
  AddDisc(a, radius, y, row);
  AddDisc(b, radius, y, row);
  // The band: points whose foot on the line a–b falls within the segment, at most `radius` off it.
  const Eigen::Vector2d axis = b - a;
  const double length = axis.norm();
  if (length > 1e-12) {
    const Eigen::Vector2d along = axis / length;
    const Eigen::Vector2d across(-along.y(), along.x());
    // Along the row, x = a.x + s: each constraint c0 + c1 * s in [lo, hi] bounds s.
    Interval s{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const auto bound = [&](const Eigen::Vector2d& n, double lo, double hi) {
      const double c0 = n.y() * (y - a.y());
      const double c1 = n.x();
      if (std::abs(c1) < 1e-12) {
        if (c0 < lo || c0 > hi) s = {};
        return;
      }
      double s0 = (lo - c0) / c1, s1 = (hi - c0) / c1;
      if (s0 > s1) std::swap(s0, s1);
      s.lo = std::max(s.lo, s0);
      s.hi = std::min(s.hi, s1);
    };
    bound(along, 0.0, length);
    bound(across, -radius, radius);
    if (!s.empty()) row.Add(a.x() + s.lo, a.x() + s.hi);
  }
  return row;
}

//! The light-frame (x, y) bounds of what the camera sees between the table top and the highest
//! receiver: where its image's corner rays cross those two heights (and the eye, if between).
//! Unbounded when a corner ray rises, or the eye is below the table top.
void VisibleReceivers(const Camera& camera, const Eigen::Matrix3d& R_LW, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const Intrinsics& k = camera.intrinsics;
  const Eigen::Vector3d eye = camera.X_WC.translation();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  lo = Eigen::Vector2d::Constant(kInf);
  hi = -lo;
  const auto add = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector2d p = (R_LW * p_W).head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  const auto unbounded = [&] {
    lo = Eigen::Vector2d::Constant(-kInf);
    hi = Eigen::Vector2d::Constant(kInf);
  };
  if (!(eye.z() > 0.0)) return unbounded();
  if (eye.z() < kHighestShadowReceiver) add(eye);
  for (const double col : {-0.5, k.width - 0.5}) {
    for (const double row : {-0.5, k.height - 0.5}) {
      const Eigen::Vector3d ray = camera.X_WC.linear() * Eigen::Vector3d((col - k.cx) / k.fx, (row - k.cy) / k.fy, 1.0);
      if (!(ray.z() < 0.0)) return unbounded();
      add(eye + (eye.z() / -ray.z()) * ray);
      const double above = eye.z() - kHighestShadowReceiver;
      add(above > 0.0 ? Eigen::Vector3d(eye + (above / -ray.z()) * ray) : eye);
    }
  }
}

//! The light-frame (x, y) bounds of the casting primitives' bounding boxes; empty (lo > hi)
//! when nothing casts.
void CastersFootprint(const Drawing& drawing, const Eigen::Matrix3d& R_LW, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const Primitive& primitive : drawing.primitives) {
    if (!primitive.casts_shadow) continue;
    const BoundingBox bounds = BoundsOf(primitive);
    // The box's extent along each light axis: |R_LB| times its half edges.
    const Eigen::Vector3d reach = (R_LW * bounds.X_WB.linear()).cwiseAbs() * bounds.half;
    const Eigen::Vector3d c = R_LW * bounds.X_WB.translation();
    lo = lo.cwiseMin(c.head<2>() - reach.head<2>());
    hi = hi.cwiseMax(c.head<2>() + reach.head<2>());
  }
}

}  // namespace

void ShadowMap::Build(const Drawing& drawing, const Eigen::Vector3d& toward_light_W, const Camera& camera) {
  cols_ = rows_ = tile_cols_ = tile_rows_ = 0;
  const Eigen::Vector3d z = toward_light_W.normalized();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  R_LW_.row(0) = x;
  R_LW_.row(1) = z.cross(x);
  R_LW_.row(2) = z;

  // The map spans the casters' footprints across the light, where the camera sees receivers,
  // and a penumbra's reach around.
  Eigen::Vector2d lo, hi;
  CastersFootprint(drawing, R_LW_, lo, hi);
  Eigen::Vector2d seen_lo, seen_hi;
  VisibleReceivers(camera, R_LW_, seen_lo, seen_hi);
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(kTile * kTexel);
  lo = lo.cwiseMax(seen_lo - margin);
  hi = hi.cwiseMin(seen_hi + margin);
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y())) return;
  const Eigen::Vector2d middle = (lo + hi) / 2.0;
  lo = lo.cwiseMax(middle - Eigen::Vector2d::Constant(kMaxHalfExtent));
  hi = hi.cwiseMin(middle + Eigen::Vector2d::Constant(kMaxHalfExtent));
  u0_ = lo.x() - kTexel;
  v0_ = lo.y() - kTexel;
  cols_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / kTexel)) + 2;
  rows_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / kTexel)) + 2;
  top_.assign(static_cast<std::size_t>(cols_) * rows_, kNone);
  id_.assign(top_.size(), -1);
  for (std::size_t i = 0; i < drawing.primitives.size(); ++i) {
    if (drawing.primitives[i].casts_shadow) Cast(drawing.primitives[i], static_cast<std::int32_t>(i));
  }

  SummariseTops();
}

void ShadowMap::SummariseTops() {
  // Each texel's highest of itself and the three after it: the four a bilinear test reads.
  quad_top_.assign(top_.size(), kNone);
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      float highest = kNone;
      for (int dy = 0; dy <= 1 && row + dy < rows_; ++dy) {
        for (int dx = 0; dx <= 1 && col + dx < cols_; ++dx) {
          highest = std::max(highest, top_[static_cast<std::size_t>(row + dy) * cols_ + col + dx]);
        }
      }
      quad_top_[static_cast<std::size_t>(row) * cols_ + col] = highest;
    }
  }
  // Each tile's own highest texel, then the highest over it and its neighbours.
  tile_cols_ = (cols_ + kTile - 1) / kTile;
  tile_rows_ = (rows_ + kTile - 1) / kTile;
  std::vector<float>& own = tile_own_;
  own.assign(static_cast<std::size_t>(tile_cols_) * tile_rows_, kNone);
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      float& tile = own[static_cast<std::size_t>(row / kTile) * tile_cols_ + col / kTile];
      tile = std::max(tile, top_[static_cast<std::size_t>(row) * cols_ + col]);
    }
  }
  tile_top_.assign(own.size(), kNone);
  for (int ty = 0; ty < tile_rows_; ++ty) {
    for (int tx = 0; tx < tile_cols_; ++tx) {
      float highest = kNone;
      for (int dy = std::max(0, ty - 1); dy <= std::min(tile_rows_ - 1, ty + 1); ++dy) {
        for (int dx = std::max(0, tx - 1); dx <= std::min(tile_cols_ - 1, tx + 1); ++dx) {
          highest = std::max(highest, own[static_cast<std::size_t>(dy) * tile_cols_ + dx]);
        }
      }
      tile_top_[static_cast<std::size_t>(ty) * tile_cols_ + tx] = highest;
    }
  }
}

void ShadowMap::Cast(const Primitive& primitive, std::int32_t id) {
  // Each row's span of texels the caster covers, and the caster's height over a texel centre.
  const auto raster = [&](const auto& span_of_row, const auto& height_at) {
    for (int row = 0; row < rows_; ++row) {
      const double v = v0_ + (row + 0.5) * kTexel;
      const Interval span = span_of_row(v);
      if (span.empty()) continue;
      const int col0 = std::max(0, static_cast<int>(std::floor((span.lo - u0_) / kTexel - 0.5)));
      const int col1 = std::min(cols_ - 1, static_cast<int>(std::ceil((span.hi - u0_) / kTexel - 0.5)));
      float* top = top_.data() + static_cast<std::size_t>(row) * cols_;
      std::int32_t* ids = id_.data() + static_cast<std::size_t>(row) * cols_;
      for (int col = col0; col <= col1; ++col) {
        const double h = height_at(u0_ + (col + 0.5) * kTexel, v);
        if (h > top[col]) {
          top[col] = static_cast<float>(h);
          ids[col] = id;
        }
      }
    }
  };
  constexpr double kNoHeight = -std::numeric_limits<double>::infinity();
  if (const auto* s = std::get_if<Sphere>(&primitive.shape)) {
    const Eigen::Vector3d c = R_LW_ * s->p_WP;
    const double r = s->radius;
    raster(
        [&](double v) {
          Interval row;
          AddDisc(c.head<2>(), r, v, row);
          return row;
        },
        [&](double u, double v) {
          const double d2 = (u - c.x()) * (u - c.x()) + (v - c.y()) * (v - c.y());
          return d2 <= r * r ? c.z() + std::sqrt(r * r - d2) : kNoHeight;
        });
  } else if (const auto* cyl = std::get_if<Cylinder>(&primitive.shape)) {
    // The footprint as the stadium about the projected axis, and the height as a cylinder's
    // across the light: within the link's radius, which only a receiver touching it would see.
    const Eigen::Vector3d axis_W = cyl->X_WP.linear().col(2) * (cyl->length / 2.0);
    const Eigen::Vector3d a = R_LW_ * (cyl->X_WP.translation() - axis_W);
    const Eigen::Vector3d b = R_LW_ * (cyl->X_WP.translation() + axis_W);
    const double r = cyl->radius;
    const Eigen::Vector2d a2 = a.head<2>(), b2 = b.head<2>(), ab = b2 - a2;
    const double ab2 = ab.squaredNorm();
    raster([&](double v) { return StadiumRow(a2, b2, r, v); },
           [&](double u, double v) {
             const Eigen::Vector2d p(u, v);
             const double s = ab2 > 1e-18 ? std::clamp((p - a2).dot(ab) / ab2, 0.0, 1.0) : 0.0;
             const double d2 = (p - (a2 + s * ab)).squaredNorm();
             return d2 <= r * r ? a.z() + s * (b.z() - a.z()) + std::sqrt(r * r - d2) : kNoHeight;
           });
  } else if (const auto* box = std::get_if<Box>(&primitive.shape)) {
    const Eigen::Matrix3d R_LP = R_LW_ * box->X_WP.linear();
    const Eigen::Vector3d c = R_LW_ * box->X_WP.translation();
    const Eigen::Vector3d half = box->size / 2.0;
    const Eigen::Vector3d reach = R_LP.cwiseAbs() * half;
    const double start = c.z() + reach.z() + kTexel;  // above the box's top toward the light
    const Eigen::Matrix3d R_PL = R_LP.transpose();
    const Eigen::Vector3d down_P = -R_PL.col(2);
    raster(
        [&](double v) {
          Interval row;
          if (std::abs(v - c.y()) <= reach.y()) row.Add(c.x() - reach.x(), c.x() + reach.x());
          return row;
        },
        [&](double u, double v) {
          const Ray ray{R_PL * (Eigen::Vector3d(u, v, start) - c), down_P};
          const std::optional<Hit> hit = IntersectBox(ray, half, 0.0);
          return hit ? start - hit->t : kNoHeight;
        });
  }
}

inline double ShadowMap::Blocked(int col, int row, double height, std::int32_t own) const {
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return 0.0;
  const std::size_t i = static_cast<std::size_t>(row) * cols_ + col;
  return id_[i] >= 0 && id_[i] != own && top_[i] > height + kBias ? 1.0 : 0.0;
}

double ShadowMap::HardLit(double u, double v, double height, std::int32_t own) const {
  // The test at the four nearest texel centres, weighted as bilinear filtering weights them:
  // an edge a texel wide instead of a staircase.
  const double fx = (u - u0_) * kTexelsPerMetre - 0.5, fy = (v - v0_) * kTexelsPerMetre - 0.5;
  const int col = static_cast<int>(std::floor(fx)), row = static_cast<int>(std::floor(fy));
  if (col >= 0 && row >= 0 && col < cols_ && row < rows_ &&
      !(quad_top_[static_cast<std::size_t>(row) * cols_ + col] > height + kBias)) {
    return 1.0;  // none of the four stands higher: most points, in one read
  }
  const double b00 = Blocked(col, row, height, own), b10 = Blocked(col + 1, row, height, own);
  const double b01 = Blocked(col, row + 1, height, own), b11 = Blocked(col + 1, row + 1, height, own);
  if (b00 + b10 + b01 + b11 == 0.0) return 1.0;
  const double wx = fx - col, wy = fy - row;
  return 1.0 - ((1 - wy) * ((1 - wx) * b00 + wx * b10) + wy * ((1 - wx) * b01 + wx * b11));
}

double ShadowMap::NearbyTop(double u, double v) const {
  const int col = static_cast<int>(std::floor((u - u0_) * kTexelsPerMetre));
  const int row = static_cast<int>(std::floor((v - v0_) * kTexelsPerMetre));
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return kNone;
  return tile_top_[static_cast<std::size_t>(row / kTile) * tile_cols_ + col / kTile];
}

double ShadowMap::Lit(const Eigen::Vector3d& p_L, std::int32_t own, double spread) const {
  const double u = p_L.x(), v = p_L.y(), height = p_L.z();
  if (spread == 0.0) return HardLit(u, v, height, own);
  const double nearby = NearbyTop(u, v);
  if (!(nearby > height + kBias)) return 1.0;  // nothing nearby stands higher toward the light
  // The widest penumbra a caster within reach could throw here; at most a tile, which the
  // neighbourhood's highest texel covers.
  const double reach = std::min((nearby - height) * spread, kTile * kTexel);
  const double centre = HardLit(u, v, height, own);
  if (reach < kTexel) return centre;
  // Far from a shadow's edge, the corners of the reach agree with the centre: no penumbra. (A
  // caster thinner than the reach, 2 cm at most, could slip between them: the fingers, seen
  // from a light more than 30 cm above them.)
  bool edge = false;
  for (const double du : {-reach, reach}) {
    for (const double dv : {-reach, reach}) edge = edge || HardLit(u + du, v + dv, height, own) != centre;
  }
  if (!edge) return centre;
  // Blocker search: the mean height of the casters within reach, which sets the penumbra.
  double sum = 0.0;
  int blockers = 0;
  const double step = 2.0 * reach / (kSamples - 1);
  const auto texel_of = [&](double x, double origin) { return static_cast<int>(std::floor((x - origin) * kTexelsPerMetre)); };
  for (int j = 0; j < kSamples; ++j) {
    const int row = texel_of(v - reach + j * step, v0_);
    for (int i = 0; i < kSamples; ++i) {
      const int col = texel_of(u - reach + i * step, u0_);
      if (Blocked(col, row, height, own) > 0.0) {
        sum += top_[static_cast<std::size_t>(row) * cols_ + col];
        ++blockers;
      }
    }
  }
  if (blockers == 0) return centre;
  const double penumbra = std::min((sum / blockers - height) * spread, reach);
  if (penumbra < kTexel) return centre;
  // Percentage-closer filtering over the penumbra, each sample the nearest texel's test.
  double blocked = 0.0;
  const double pcf_step = 2.0 * penumbra / (kSamples - 1);
  for (int j = 0; j < kSamples; ++j) {
    const int row = texel_of(v - penumbra + j * pcf_step, v0_);
    for (int i = 0; i < kSamples; ++i) blocked += Blocked(texel_of(u - penumbra + i * pcf_step, u0_), row, height, own);
  }
  return 1.0 - blocked / (kSamples * kSamples);
}

}  // namespace simrip::render
