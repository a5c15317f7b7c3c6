// SimRip — from an image region and the head camera's pose to an object on the table plane.
//
// Objects rest on the table (z = 0 in W). A ball or a block is centrally symmetric, so its
// silhouette's centroid is, to within a pixel at these sizes, the image of its centre, and the
// centre lies at height h above the table: the radius of a ball, half the edge of a block. The
// ray through the centroid is therefore cut with the plane z = h, not z = 0 (which would land
// on the far side of the object, by h times the ray's horizontal-to-vertical slope). h comes
// from the silhouette's area, scaled back to metres at the depth found, and is refined by
// iterating: the first pass assumes h = 0.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "sensing/region_features.hpp"

namespace simrip::sensing {

//! Where an object stands on the table, and how big it is.
struct TableObject {
  Eigen::Vector3d p_WO;  //!< centre, in W
  double size = 0.0;     //!< diameter of a ball, edge of a block, metres
};

//! Where the ray through image point (u, v) meets the plane z = height in W; none if the ray
//! is parallel to it or meets it behind the camera.
std::optional<Eigen::Vector3d> PixelOnPlane(const render::Intrinsics& intrinsics, const Eigen::Isometry3d& X_WC,
                                            double u, double v, double height);

//! The object a region shows, from its centroid, area and shape and the camera's pose X_WC
//! (forward kinematics of the sensed joint angles); none if its ray misses the table plane.
std::optional<TableObject> ProjectToTable(const RegionFeatures& region, const render::Intrinsics& intrinsics,
                                          const Eigen::Isometry3d& X_WC);

}  // namespace simrip::sensing
