#include "bench/foreign/pov_scene.hpp"

#include <sstream>

namespace simrip::bench {
namespace {

//! W's axes in POV-Ray's order: x, then z (POV's up), then y.
Eigen::Vector3d Pov(const Eigen::Vector3d& w) { return {w.x(), w.z(), w.y()}; }

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(9);
  out << "<" << v.x() << ", " << v.y() << ", " << v.z() << ">";
  return out.str();
}

std::string Srgb(const render::Rgb& rgb) {
  return "srgb " + Vec(Eigen::Vector3d(rgb[0], rgb[1], rgb[2]) / 255.0);
}

//! POV-Ray's `matrix` for the pose X_WP: rows are the images of P's axes, then the origin.
std::string Matrix(const Eigen::Isometry3d& X_WP) {
  Eigen::Matrix3d swap;
  swap << 1, 0, 0, 0, 0, 1, 0, 1, 0;
  const Eigen::Matrix3d R = swap * X_WP.linear() * swap;
  const Eigen::Vector3d p = Pov(X_WP.translation());
  std::ostringstream out;
  out.precision(12);
  out << "matrix <";
  for (int axis = 0; axis < 3; ++axis) out << R(0, axis) << ", " << R(1, axis) << ", " << R(2, axis) << ", ";
  out << p.x() << ", " << p.y() << ", " << p.z() << ">";
  return out.str();
}

}  // namespace

std::string PovScene(const render::Drawing& drawing, const render::Camera& camera, const PovLight& light) {
  const render::Intrinsics& k = camera.intrinsics;
  const Eigen::Matrix3d& R_WC = camera.X_WC.linear();
  // POV-Ray shoots pixel (col, row)'s ray along direction + x * right + y * up with
  // x = (col + 0.5) / width - 0.5 and y = 0.5 - (row + 0.5) / height; the pinhole's ray is
  // R_WC ((col - cx) / fx, (row - cy) / fy, 1).
  const Eigen::Vector3d direction =
      R_WC * Eigen::Vector3d((k.width / 2.0 - 0.5 - k.cx) / k.fx, (k.height / 2.0 - 0.5 - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d right = R_WC * Eigen::Vector3d(k.width / k.fx, 0.0, 0.0);
  const Eigen::Vector3d up = R_WC * Eigen::Vector3d(0.0, -k.height / k.fy, 0.0);
  const Eigen::Vector3d colour(light.colour[0], light.colour[1], light.colour[2]);

  std::ostringstream pov;
  pov << "// Written by SimRip's bench/foreign_frames: a tabletop seen by the robot's head camera.\n"
      << "#version 3.7;\n"
      << "global_settings { assumed_gamma 1.0 ambient_light rgb " << Vec(colour) << " }\n"
      << "camera { perspective location " << Vec(Pov(camera.X_WC.translation())) << " direction "
      << Vec(Pov(direction)) << " right " << Vec(Pov(right)) << " up " << Vec(Pov(up)) << " }\n"
      << "light_source { " << Vec(Pov(light.position_W)) << " color rgb " << Vec(colour);
  if (light.area_size > 0.0) {
    pov << " area_light " << Vec(Eigen::Vector3d(light.area_size, 0, 0)) << ", "
        << Vec(Eigen::Vector3d(0, 0, light.area_size)) << ", 9, 9 adaptive 1 jitter circular orient";
  }
  pov << " }\n"
      << "background { color " << Srgb(drawing.background) << " }\n";
  const auto finish = [&](bool shiny) {
    std::ostringstream out;
    out << "finish { ambient " << light.ambient << " diffuse " << 1.0 - light.ambient;
    if (shiny) out << " specular " << light.specular << " roughness " << light.roughness;
    out << " }";
    return out.str();
  };
  if (drawing.floor) {
    pov << "plane { y, " << drawing.floor->z << " pigment { color " << Srgb(drawing.floor->color) << " } "
        << finish(false) << " }\n";
  }
  for (const render::Primitive& primitive : drawing.primitives) {
    const std::string look =
        " pigment { color " + Srgb(primitive.color) + " } " + finish(primitive.casts_shadow) + " ";
    if (const auto* s = std::get_if<render::Sphere>(&primitive.shape)) {
      pov << "sphere { " << Vec(Pov(s->p_WP)) << ", " << s->radius << look << "}\n";
    } else if (const auto* b = std::get_if<render::Box>(&primitive.shape)) {
      const Eigen::Vector3d half = Pov(b->size / 2.0);
      pov << "box { " << Vec(-half) << ", " << Vec(half) << look << Matrix(b->X_WP) << " }\n";
    } else if (const auto* c = std::get_if<render::Cylinder>(&primitive.shape)) {
      const Eigen::Vector3d half(0.0, c->length / 2.0, 0.0);  // P's z axis, in POV's order
      pov << "cylinder { " << Vec(-half) << ", " << Vec(half) << ", " << c->radius << look << Matrix(c->X_WP)
          << " }\n";
    }
  }
  return pov.str();
}

}  // namespace simrip::bench
