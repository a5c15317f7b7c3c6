// SimRip — the render loop: background and floor first, then each primitive ray-cast over its
// screen rectangle against a depth buffer.
#include "render/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>
#include <vector>

#include "render/check.hpp"
#include "render/intersect.hpp"
#include "render/screen_rect.hpp"
#include "render/shadow_map.hpp"
#include "render/shadow_reach.hpp"

namespace simrip::render {
namespace {

//! The frame being drawn into a Rendering (its depth image is the depth buffer), with each
//! column's and row's ray slope.
class Canvas {
 public:
  //! Without `with_ids` the id image is released and never written: a camera needs only the
  //! colours (and the depth buffer, which decides them).
  Canvas(const Intrinsics& k, const Light& light, Rgb background, bool with_ids, Rendering& out)
      : k_(k), ambient_(light.ambient), specular_(light.specular), shininess_(light.shininess),
        // A highlight dimmer than half a level is not drawn: (n · h)^shininess below this.
        least_n_dot_h_(light.specular > 0.0 ? std::pow(0.5 / (255.0 * light.specular), 1.0 / light.shininess) : 2.0),
        tint_(light.tint), background_(Shade(background, 1.0)), out_(out), with_ids_(with_ids), x_(k.width),
        y_(k.height) {
    out.image.create(k.height, k.width, CV_8UC3);
    if (with_ids) {
      out.ids.create(k.height, k.width, CV_32SC1);
    } else {
      out.ids.release();
    }
    out.depth.create(k.height, k.width, CV_64FC1);
    for (int col = 0; col < k.width; ++col) x_[col] = (col - k.cx) / k.fx;
    for (int row = 0; row < k.height; ++row) y_[row] = (row - k.cy) / k.fy;
  }

  //! Shadows from buffers.map, tested where buffers.reach is set, for a camera at X_WC: every
  //! pixel's primitive and facing are kept as it is drawn, for ShadePass. The buffers must
  //! outlive the canvas.
  void CastShadows(Rendering::ShadowBuffers& buffers, double softness, const Eigen::Isometry3d& X_WC) {
    shadows_ = &buffers.map;
    reach_ = &buffers.reach;
    facing_ = &buffers.facing;
    facing_->create(k_.height, k_.width, CV_64FC1);
    highlight_ = &buffers.highlight;
    if (specular_ > 0.0) highlight_->create(k_.height, k_.width, CV_64FC1);
    if (with_ids_) {
      pixel_ids_ = &out_.ids;
    } else {
      pixel_ids_ = &buffers.ids;
      pixel_ids_->create(k_.height, k_.width, CV_32SC1);
    }
    spread_ = std::tan(softness);
    ray_to_light_ = shadows_->R_LW() * X_WC.linear();
    eye_L_ = shadows_->R_LW() * X_WC.translation();
  }

  //! This canvas drawing only rows offset, offset + step, ... of the frame: canvases of the
  //! same frame with different offsets write disjoint pixels, so threads can share a frame.
  Canvas Rows(int offset, int step) const {
    Canvas band = *this;
    band.offset_ = offset;
    band.step_ = step;
    return band;
  }

  //! Every pixel the background: for frames without a floor in view.
  void Clear() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int row = offset_; row < k_.height; row += step_) {
      cv::Vec3b* image = out_.image.ptr<cv::Vec3b>(row);
      std::fill(image, image + k_.width, background_);
      double* depth = out_.depth.ptr<double>(row);
      std::fill(depth, depth + k_.width, kInf);
      if (std::int32_t* ids = IdsRow(row)) std::fill(ids, ids + k_.width, kNoPrimitive);
    }
  }

  double Intensity(double n_dot_light) const { return ambient_ + (1.0 - ambient_) * std::max(0.0, n_dot_light); }

  //! The colour `rgb` lit to `intensity`, plus a white highlight of `highlight` (0 to 1), both
  //! in the light's colour.
  cv::Vec3b Shade(const Rgb& rgb, double intensity, double highlight = 0.0) const {
    const auto channel = [&](int k) {
      return static_cast<std::uint8_t>(std::min((rgb[k] * intensity + 255.0 * highlight) * tint_[k] + 0.5, 255.0));
    };
    return {channel(2), channel(1), channel(0)};
  }

  //! Darkens what the drawn pixels in shadow show, once every primitive is drawn: each pixel in
  //! the reach whose surface faces the light is tested once, whatever was drawn over it. The
  //! floor is never shadowed: the map holds only what stands on the table.
  void ShadePass(const Drawing& drawing) {
    if (!shadows_) return;
    for (int row = offset_; row < k_.height; row += step_) {
      const std::uint8_t* reach = reach_->ptr<std::uint8_t>(row);
      const std::int32_t* ids = pixel_ids_->ptr<std::int32_t>(row);
      const double* facing = facing_->ptr<double>(row);
      const double* highlight = specular_ > 0.0 ? highlight_->ptr<double>(row) : nullptr;
      const double* depth = out_.depth.ptr<double>(row);
      cv::Vec3b* image = out_.image.ptr<cv::Vec3b>(row);
      const Eigen::Vector3d row_dir = ray_to_light_.col(1) * y_[row] + ray_to_light_.col(2);
      for (int col = 0; col < k_.width; ++col) {
        const std::int32_t id = ids[col];
        if (reach[col] == 0 || id < 0 || !(facing[col] > 0.0)) continue;
        const Eigen::Vector3d p_L = eye_L_ + depth[col] * (ray_to_light_.col(0) * x_[col] + row_dir);
        const double lit = shadows_->Lit(p_L, id, spread_);
        if (lit == 1.0) continue;
        image[col] = Shade(drawing.primitives[static_cast<std::size_t>(id)].color, Intensity(facing[col], lit),
                           highlight ? lit * highlight[col] : 0.0);
      }
    }
  }

  //! The intensity of a surface turned `n_dot_light` to the light, lit by `lit` of it.
  double Intensity(double n_dot_light, double lit) const {
    return ambient_ + (1.0 - ambient_) * lit * std::max(0.0, n_dot_light);
  }

  //! The highlight on a glossy surface with unit normal n seen along the ray d (any length),
  //! given n · l, n · d and l · d for the unit direction l toward the light.
  double Highlight(double n_dot_light, double n_dot_d, double l_dot_d, double d_norm) const {
    if (!(n_dot_light > 0.0)) return 0.0;
    // h = (l + v) / |l + v| with v = -d / |d| toward the eye.
    const double n_dot_v = -n_dot_d / d_norm, l_dot_v = -l_dot_d / d_norm;
    const double n_dot_h = (n_dot_light + n_dot_v) / std::sqrt(std::max(2.0 + 2.0 * l_dot_v, 1e-12));
    return n_dot_h > least_n_dot_h_ ? specular_ * std::pow(n_dot_h, shininess_) : 0.0;
  }

  //! Clears the frame to the floor plane where an eye above it sees the plane, and to the
  //! background elsewhere: one plane test per pixel, and every pixel written once. False (and
  //! nothing written) for an eye not above the floor.
  bool ClearToFloor(const Eigen::Isometry3d& X_WC, const Floor& floor, const Eigen::Vector3d& toward_light_W) {
    const double height = floor.z - X_WC.translation().z();  // negative: the eye is above
    if (!(height < 0.0)) return false;
    const Eigen::Vector3d down_rate = X_WC.linear().row(2);  // z_W of a camera ray per unit of x_C, y_C, z_C
    const cv::Vec3b color = Shade(floor.color, Intensity(toward_light_W.z()));
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int row = offset_; row < k_.height; row += step_) {
      const double row_rate = down_rate.y() * y_[row] + down_rate.z();
      double* depth = out_.depth.ptr<double>(row);
      cv::Vec3b* image = out_.image.ptr<cv::Vec3b>(row);
      std::int32_t* ids = IdsRow(row);
      for (int col = 0; col < k_.width; ++col) {
        const double rate = down_rate.x() * x_[col] + row_rate;
        const double t = height / rate;
        const bool seen = rate < 0.0 && t > kNearDepth;
        depth[col] = seen ? t : kInf;
        image[col] = seen ? color : background_;
        if (ids) ids[col] = seen ? kFloorId : kNoPrimitive;
      }
    }
    return true;
  }

  //! Ray-casts a box of half edge lengths `half` centred on its frame P over `rect`. Only the
  //! faces turned toward the eye can be where a ray enters, and a ray enters through the one
  //! its plane hit lies on: one division per face tried instead of the slab test's six, with
  //! IntersectBox's entering time (s * half - o) / d and its outward normal.
  void DrawBox(const PixelRect& rect, const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& eye_P,
               const Eigen::Vector3d& toward_light_P, Rgb rgb, bool glossy, std::int32_t id,
               const Eigen::Vector3d& half) {
    const bool shiny = glossy && specular_ > 0.0;
    if (!(half.minCoeff() > 0.0)) return;
    struct Face {
      int k, j0, j1;   // the face's axis and the other two
      double side;     // +1 or -1: which end of axis k
      double num;      // side * half[k] - eye_P[k]
      cv::Vec3b color;
      double n_dot_light;
      double facing;   // how squarely the eye sees it, to try the likeliest face first
    };
    std::array<Face, 3> faces;
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      const double o = eye_P[k];
      if (!(std::abs(o) > half[k])) continue;  // inside this slab: no face of axis k faces the eye
      const double side = o > 0.0 ? 1.0 : -1.0;
      faces[count++] = {k, (k + 1) % 3, (k + 2) % 3, side, side * half[k] - o,
                        Shade(rgb, Intensity(side * toward_light_P[k])), side * toward_light_P[k], std::abs(o) / half[k]};
    }
    if (count == 0) return;  // the eye is inside (or on) the box: it sees out through it
    std::sort(faces.begin(), faces.begin() + count, [](const Face& a, const Face& b) { return a.facing > b.facing; });
    const double e[3] = {eye_P.x(), eye_P.y(), eye_P.z()};
    const double h[3] = {half.x(), half.y(), half.z()};
    // The plane hit of face `f` of axis K, if the ray moves toward the plane and meets it on the face.
    const auto on_face = [&]<int K>(const Face& f, const double* d, double& t) {
      constexpr int J0 = (K + 1) % 3, J1 = (K + 2) % 3;
      if (!(d[K] * f.side < 0.0)) return false;
      t = f.num / d[K];
      return std::abs(e[J0] + t * d[J0]) <= h[J0] && std::abs(e[J1] + t * d[J1]) <= h[J1];
    };
    for (int row = FirstRow(rect.row0); row <= rect.row1; row += step_) {
      const Eigen::Vector3d row_dir = R_PC.col(1) * y_[row] + R_PC.col(2);
      const Row buffers = RowAt(row);
      for (int col = rect.col0; col <= rect.col1; ++col) {
        const Eigen::Vector3d dv = R_PC.col(0) * x_[col] + row_dir;
        const double d[3] = {dv.x(), dv.y(), dv.z()};
        for (int f = 0; f < count; ++f) {
          const Face& face = faces[f];
          double t;
          const bool hit = face.k == 0   ? on_face.template operator()<0>(face, d, t)
                           : face.k == 1 ? on_face.template operator()<1>(face, d, t)
                                         : on_face.template operator()<2>(face, d, t);
          if (!hit) continue;
          // This face is where the ray enters.
          if (!(t > kNearDepth && t < buffers.depth[col])) break;
          const double highlight =
              shiny ? Highlight(face.n_dot_light, face.side * d[face.k], toward_light_P.dot(dv), dv.norm()) : 0.0;
          buffers.Put(col, t, id, highlight > 0.0 ? Shade(rgb, Intensity(face.n_dot_light), highlight) : face.color,
                      face.n_dot_light, highlight);
          break;
        }
      }
    }
  }

  //! Ray-casts one primitive over `rect`: rays leave `eye_P` along R_PC * (x, y, 1) in the
  //! primitive's frame P, where `intersect` finds their entering hit.
  template <class Intersect>
  void DrawPrimitive(const PixelRect& rect, const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& eye_P,
                     const Eigen::Vector3d& toward_light_P, Rgb rgb, bool glossy, std::int32_t id,
                     Intersect intersect) {
    const bool shiny = glossy && specular_ > 0.0;
    for (int row = FirstRow(rect.row0); row <= rect.row1; row += step_) {
      const Eigen::Vector3d row_dir = R_PC.col(1) * y_[row] + R_PC.col(2);
      const Row buffers = RowAt(row);
      for (int col = rect.col0; col <= rect.col1; ++col) {
        const Eigen::Vector3d d = R_PC.col(0) * x_[col] + row_dir;
        const std::optional<Hit> hit = intersect(Ray{eye_P, d});
        if (!hit || hit->t >= buffers.depth[col]) continue;
        const double n_dot_light = hit->normal.dot(toward_light_P);
        const double highlight =
            shiny ? Highlight(n_dot_light, hit->normal.dot(d), toward_light_P.dot(d), d.norm()) : 0.0;
        buffers.Put(col, hit->t, id, Shade(rgb, Intensity(n_dot_light), highlight), n_dot_light, highlight);
      }
    }
  }

 private:
  //! This canvas's first row at or after `row`.
  int FirstRow(int row) const { return row + ((offset_ - row) % step_ + step_) % step_; }

  //! The row of the pixel ids being kept, or null when none are.
  std::int32_t* IdsRow(int row) const {
    if (pixel_ids_) return pixel_ids_->ptr<std::int32_t>(row);
    return with_ids_ ? out_.ids.ptr<std::int32_t>(row) : nullptr;
  }

  //! One row of the frame's buffers; the ids, facing and highlights are null where not kept
  //! (the highlights are kept only for a light with them).
  struct Row {
    double* depth;
    cv::Vec3b* image;
    std::int32_t* ids;
    double* facing;
    double* highlight;

    void Put(int col, double t, std::int32_t id, const cv::Vec3b& color, double n_dot_light, double shine) const {
      depth[col] = t;
      image[col] = color;
      if (ids) ids[col] = id;
      if (facing) facing[col] = n_dot_light;
      if (highlight) highlight[col] = shine;
    }
  };
  Row RowAt(int row) const {
    return {out_.depth.ptr<double>(row), out_.image.ptr<cv::Vec3b>(row), IdsRow(row),
            shadows_ ? facing_->ptr<double>(row) : nullptr,
            shadows_ && specular_ > 0.0 ? highlight_->ptr<double>(row) : nullptr};
  }

  Intrinsics k_;
  double ambient_;
  double specular_, shininess_;
  double least_n_dot_h_;  //!< n · h below which no highlight shows
  std::array<double, 3> tint_;  //!< the light's colour
  cv::Vec3b background_;
  Rendering& out_;
  bool with_ids_;
  std::vector<double> x_;  //!< x_C / z_C of each column's ray
  std::vector<double> y_;  //!< y_C / z_C of each row's ray
  int offset_ = 0;         //!< the rows drawn: offset_, offset_ + step_, ...
  int step_ = 1;
  const ShadowMap* shadows_ = nullptr;  //!< none: no shadows
  const cv::Mat* reach_ = nullptr;      //!< the pixels a shadow can fall on
  cv::Mat* facing_ = nullptr;           //!< with shadows, each pixel's n · toward_light
  cv::Mat* highlight_ = nullptr;        //!< with shadows, each pixel's highlight where lit
  cv::Mat* pixel_ids_ = nullptr;        //!< with shadows, each pixel's id (out.ids or a scratch)
  double spread_ = 0.0;  //!< tan of the light's softness
  Eigen::Matrix3d ray_to_light_;  //!< R_LW R_WC: a camera ray's direction in the light frame
  Eigen::Vector3d eye_L_;
};

//! The corners of the box [-half, half]^3 of frame P, in C.
BoxCorners CornersIn(const Eigen::Isometry3d& X_CP, const Eigen::Vector3d& half) {
  BoxCorners corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners[i] = X_CP * half.cwiseProduct(sign);
  }
  return corners;
}

//! Draws a primitive whose frame P is at X_CP, bounded by the box of `half` edge lengths.
template <class Intersect>
void Draw(Canvas& canvas, const Intrinsics& k, const Eigen::Isometry3d& X_CP, const Eigen::Vector3d& half,
          const Eigen::Vector3d& toward_light_C, const Primitive& primitive, std::int32_t id, Intersect intersect) {
  const std::optional<PixelRect> rect = ScreenRect(CornersIn(X_CP, half), k);
  if (!rect) return;
  const Eigen::Matrix3d R_PC = X_CP.linear().transpose();
  const Eigen::Vector3d eye_P = -(R_PC * X_CP.translation());
  canvas.DrawPrimitive(*rect, R_PC, eye_P, R_PC * toward_light_C, primitive.color, primitive.glossy, id, intersect);
}

void DrawBox(Canvas& canvas, const Intrinsics& k, const Eigen::Isometry3d& X_CP, const Eigen::Vector3d& half,
             const Eigen::Vector3d& toward_light_C, const Primitive& primitive, std::int32_t id) {
  const std::optional<PixelRect> rect = ScreenRect(CornersIn(X_CP, half), k);
  if (!rect) return;
  const Eigen::Matrix3d R_PC = X_CP.linear().transpose();
  const Eigen::Vector3d eye_P = -(R_PC * X_CP.translation());
  canvas.DrawBox(*rect, R_PC, eye_P, R_PC * toward_light_C, primitive.color, primitive.glossy, id, half);
}

std::expected<void, std::string> RenderAll(const Drawing& drawing, const Camera& camera, bool with_ids, int threads,
                                           Rendering& out) {
  if (auto ok = CheckCamera(camera); !ok) return std::unexpected(ok.error());
  if (auto ok = CheckDrawing(drawing); !ok) return std::unexpected(ok.error());
  const Intrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse(Eigen::Isometry);
  const Eigen::Vector3d toward_light_W = drawing.light.toward_light_W.normalized();
  const Eigen::Vector3d toward_light_C = X_CW.linear() * toward_light_W;

  Canvas frame(k, drawing.light, drawing.background, with_ids, out);
  // One map for the frame, built before the threads share it.
  if (drawing.light.casts_shadows) {
    Rendering::ShadowBuffers& buffers = out.shadow_buffers;
    buffers.map.Build(drawing, toward_light_W, camera);
    MarkShadowReach(drawing, camera, toward_light_W, drawing.light.softness, buffers.reach);
    frame.CastShadows(buffers, drawing.light.softness, camera.X_WC);
  }
  const auto draw = [&](Canvas canvas) {
    if (!(drawing.floor && canvas.ClearToFloor(camera.X_WC, *drawing.floor, toward_light_W))) canvas.Clear();
    for (std::size_t i = 0; i < drawing.primitives.size(); ++i) {
      const Primitive& primitive = drawing.primitives[i];
      const auto id = static_cast<std::int32_t>(i);
      if (const auto* s = std::get_if<Sphere>(&primitive.shape)) {
        // A sphere's frame is C moved to its centre: no rotation per pixel.
        Eigen::Isometry3d X_CP = Eigen::Isometry3d::Identity();
        X_CP.translation() = X_CW * s->p_WP;
        Draw(canvas, k, X_CP, Eigen::Vector3d::Constant(s->radius), toward_light_C, primitive, id,
             [r = s->radius](const Ray& ray) { return IntersectSphere(ray, Eigen::Vector3d::Zero(), r, kNearDepth); });
      } else if (const auto* b = std::get_if<Box>(&primitive.shape)) {
        DrawBox(canvas, k, X_CW * b->X_WP, b->size / 2.0, toward_light_C, primitive, id);
      } else if (const auto* c = std::get_if<Cylinder>(&primitive.shape)) {
        const double half_length = c->length / 2.0;
        Draw(canvas, k, X_CW * c->X_WP, Eigen::Vector3d(c->radius, c->radius, half_length), toward_light_C,
             primitive, id,
             [r = c->radius, half_length](const Ray& ray) { return IntersectCylinder(ray, r, half_length, kNearDepth); });
      }
    }
    canvas.ShadePass(drawing);
  };
  // Every pixel is computed alone, by the same code whichever thread draws it: the frame is
  // the same bits for any number of threads. Rows interleave so the threads share the work
  // whatever part of the image the drawing fills.
  const int bands = std::clamp(threads, 1, std::max(1, k.height));
  std::vector<std::jthread> helpers;
  helpers.reserve(static_cast<std::size_t>(bands - 1));
  for (int band = 1; band < bands; ++band) helpers.emplace_back(draw, frame.Rows(band, bands));
  draw(frame.Rows(0, bands));
  return {};
}

}  // namespace

std::expected<void, std::string> RenderInto(const Drawing& drawing, const Camera& camera, Rendering& out) {
  return RenderAll(drawing, camera, true, 1, out);
}

std::expected<void, std::string> RenderImageInto(const Drawing& drawing, const Camera& camera, Rendering& out,
                                                 int threads) {
  return RenderAll(drawing, camera, false, threads, out);
}

std::expected<Rendering, std::string> RenderWithIds(const Drawing& drawing, const Camera& camera) {
  Rendering out;
  if (auto ok = RenderInto(drawing, camera, out); !ok) return std::unexpected(std::move(ok.error()));
  return out;
}

std::expected<cv::Mat, std::string> Render(const Drawing& drawing, const Camera& camera) {
  auto rendering = RenderWithIds(drawing, camera);
  if (!rendering) return std::unexpected(std::move(rendering.error()));
  return std::move(rendering->image);
}

}  // namespace simrip::render
