// SimRip — the table helper of the renderer's drawing.
#include "render/drawing.hpp"

namespace simrip::render {

Primitive MakeTable(const Eigen::Vector3d& size, Rgb color) {
  Box table;
  table.X_WP.translation() = Eigen::Vector3d(0.0, 0.0, -size.z() / 2.0);
  table.size = size;
  return Primitive{table, color, false};
}

}  // namespace simrip::render
