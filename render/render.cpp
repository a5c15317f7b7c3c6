// SimRip — the render loop: background and floor first, then each primitive ray-cast over its
// screen rectangle against a depth buffer.
#include "render/render.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "render/check.hpp"
#include "render/intersect.hpp"
#include "render/screen_rect.hpp"

namespace simrip::render {
namespace {

cv::Vec3b Shade(const Rgb& rgb, double intensity) {
  const auto channel = [intensity](std::uint8_t c) { return static_cast<std::uint8_t>(c * intensity + 0.5); };
  return {channel(rgb[2]), channel(rgb[1]), channel(rgb[0])};
}

//! The frame being drawn into a Rendering (its depth image is the depth buffer), with each
//! column's and row's ray slope.
class Canvas {
 public:
  Canvas(const Intrinsics& k, double ambient, Rgb background, Rendering& out)
      : k_(k), ambient_(ambient), out_(out), x_(k.width), y_(k.height) {
    out.image.create(k.height, k.width, CV_8UC3);
    out.image.setTo(cv::Scalar(background[2], background[1], background[0]));
    out.ids.create(k.height, k.width, CV_32SC1);
    out.ids.setTo(cv::Scalar(kNoPrimitive));
    out.depth.create(k.height, k.width, CV_64FC1);
    out.depth.setTo(cv::Scalar(std::numeric_limits<double>::infinity()));
    for (int col = 0; col < k.width; ++col) x_[col] = (col - k.cx) / k.fx;
    for (int row = 0; row < k.height; ++row) y_[row] = (row - k.cy) / k.fy;
  }

  double Intensity(double n_dot_light) const { return ambient_ + (1.0 - ambient_) * std::max(0.0, n_dot_light); }

  //! The floor plane, for an eye above it: one plane test per pixel.
  void DrawFloor(const Eigen::Isometry3d& X_WC, const Floor& floor, const Eigen::Vector3d& toward_light_W) {
    const double height = floor.z - X_WC.translation().z();  // negative: the eye is above
    if (!(height < 0.0)) return;
    const Eigen::Vector3d down_rate = X_WC.linear().row(2);  // z_W of a camera ray per unit of x_C, y_C, z_C
    const cv::Vec3b color = Shade(floor.color, Intensity(toward_light_W.z()));
    for (int row = 0; row < k_.height; ++row) {
      const double row_rate = down_rate.y() * y_[row] + down_rate.z();
      for (int col = 0; col < k_.width; ++col) {
        const double rate = down_rate.x() * x_[col] + row_rate;
        if (!(rate < 0.0)) continue;
        const double t = height / rate;
        if (t <= kNearDepth) continue;
        Put(row, col, t, kFloorId, color);
      }
    }
  }

  //! Ray-casts one primitive over `rect`: rays leave `eye_P` along R_PC * (x, y, 1) in the
  //! primitive's frame P, where `intersect` finds their entering hit.
  template <class Intersect>
  void DrawPrimitive(const PixelRect& rect, const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& eye_P,
                     const Eigen::Vector3d& toward_light_P, Rgb rgb, std::int32_t id, Intersect intersect) {
    for (int row = rect.row0; row <= rect.row1; ++row) {
      const Eigen::Vector3d row_dir = R_PC.col(1) * y_[row] + R_PC.col(2);
      for (int col = rect.col0; col <= rect.col1; ++col) {
        const std::optional<Hit> hit = intersect(Ray{eye_P, R_PC.col(0) * x_[col] + row_dir});
        if (!hit || hit->t >= out_.depth.ptr<double>(row)[col]) continue;
        Put(row, col, hit->t, id, Shade(rgb, Intensity(hit->normal.dot(toward_light_P))));
      }
    }
  }

 private:
  void Put(int row, int col, double t, std::int32_t id, const cv::Vec3b& color) {
    out_.depth.ptr<double>(row)[col] = t;
    out_.ids.ptr<std::int32_t>(row)[col] = id;
    out_.image.ptr<cv::Vec3b>(row)[col] = color;
  }

  Intrinsics k_;
  double ambient_;
  Rendering& out_;
  std::vector<double> x_;  //!< x_C / z_C of each column's ray
  std::vector<double> y_;  //!< y_C / z_C of each row's ray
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
          const Eigen::Vector3d& toward_light_C, Rgb rgb, std::int32_t id, Intersect intersect) {
  const std::optional<PixelRect> rect = ScreenRect(CornersIn(X_CP, half), k);
  if (!rect) return;
  const Eigen::Matrix3d R_PC = X_CP.linear().transpose();
  const Eigen::Vector3d eye_P = -(R_PC * X_CP.translation());
  canvas.DrawPrimitive(*rect, R_PC, eye_P, R_PC * toward_light_C, rgb, id, intersect);
}

}  // namespace

std::expected<void, std::string> RenderInto(const Scene& scene, const Camera& camera, Rendering& out) {
  if (auto ok = CheckCamera(camera); !ok) return std::unexpected(ok.error());
  if (auto ok = CheckScene(scene); !ok) return std::unexpected(ok.error());
  const Intrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse(Eigen::Isometry);
  const Eigen::Vector3d toward_light_W = scene.light.toward_light_W.normalized();
  const Eigen::Vector3d toward_light_C = X_CW.linear() * toward_light_W;

  Canvas canvas(k, scene.light.ambient, scene.background, out);
  if (scene.floor) canvas.DrawFloor(camera.X_WC, *scene.floor, toward_light_W);
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& primitive = scene.primitives[i];
    const auto id = static_cast<std::int32_t>(i);
    if (const auto* s = std::get_if<Sphere>(&primitive.shape)) {
      // A sphere's frame is C moved to its centre: no rotation per pixel.
      Eigen::Isometry3d X_CP = Eigen::Isometry3d::Identity();
      X_CP.translation() = X_CW * s->p_WP;
      Draw(canvas, k, X_CP, Eigen::Vector3d::Constant(s->radius), toward_light_C, primitive.color, id,
           [r = s->radius](const Ray& ray) { return IntersectSphere(ray, Eigen::Vector3d::Zero(), r, kNearDepth); });
    } else if (const auto* b = std::get_if<Box>(&primitive.shape)) {
      const Eigen::Vector3d half = b->size / 2.0;
      Draw(canvas, k, X_CW * b->X_WP, half, toward_light_C, primitive.color, id,
           [half](const Ray& ray) { return IntersectBox(ray, half, kNearDepth); });
    } else if (const auto* c = std::get_if<Cylinder>(&primitive.shape)) {
      const double half_length = c->length / 2.0;
      Draw(canvas, k, X_CW * c->X_WP, Eigen::Vector3d(c->radius, c->radius, half_length), toward_light_C,
           primitive.color, id,
           [r = c->radius, half_length](const Ray& ray) { return IntersectCylinder(ray, r, half_length, kNearDepth); });
    }
  }
  return {};
}

std::expected<Rendering, std::string> RenderWithIds(const Scene& scene, const Camera& camera) {
  Rendering out;
  if (auto ok = RenderInto(scene, camera, out); !ok) return std::unexpected(std::move(ok.error()));
  return out;
}

std::expected<cv::Mat, std::string> Render(const Scene& scene, const Camera& camera) {
  auto rendering = RenderWithIds(scene, camera);
  if (!rendering) return std::unexpected(std::move(rendering.error()));
  return std::move(rendering->image);
}

}  // namespace simrip::render
