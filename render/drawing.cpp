// SimRip — the helpers of the renderer's drawing: a primitive's bounding box, the table.
#include "render/drawing.hpp"

namespace simrip::render {

BoundingBox BoundsOf(const Primitive& primitive) {
  BoundingBox bounds;
  if (const auto* s = std::get_if<Sphere>(&primitive.shape)) {
    bounds.X_WB.translation() = s->p_WP;
    bounds.half = Eigen::Vector3d::Constant(s->radius);
  } else if (const auto* b = std::get_if<Box>(&primitive.shape)) {
    bounds.X_WB = b->X_WP;
    bounds.half = b->size / 2.0;
  } else {
    const auto& c = std::get<Cylinder>(primitive.shape);
    bounds.X_WB = c.X_WP;
    bounds.half = Eigen::Vector3d(c.radius, c.radius, c.length / 2.0);
  }
  return bounds;
}

Primitive MakeTable(const Eigen::Vector3d& size, Rgb color) {
  Box table;
  table.X_WP.translation() = Eigen::Vector3d(0.0, 0.0, -size.z() / 2.0);
  table.size = size;
  return Primitive{table, color, false};
}

}  // namespace simrip::render
