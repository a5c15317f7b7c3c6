// SimRip — what the head camera could see, decided from the truth: the true table, objects and
// arm (posed from the true joints) rendered from the camera those joints put, and each object's
// pixels counted. The user's hand is not in the truth file, so it hides nothing here.
#pragma once

#include <vector>

#include "evaluation/truth_file.hpp"
#include "render/camera.hpp"

namespace simrip {

//! The fixed parts of the tabletop the rendering needs (from the plant's configuration).
struct TruthScene {
  ArmModel arm;
  Eigen::Vector3d table_size = Eigen::Vector3d::Zero();
  double floor_z = -0.75;
  render::Intrinsics intrinsics;
};

//! The plant's own tabletop, as its default configuration builds it.
TruthScene PlantTruthScene();

//! Pixels of an object the camera must see for it to count as in view: a 4.5 cm token at the
//! far end of the table covers some 400, one cut to a sliver by a neighbour or the border 30.
inline constexpr int kSeenPixels = 30;

//! X_WC: the head camera where the truth's joints put it.
Eigen::Isometry3d TrueCameraPose(const TruthScene& scene, const TrueRobot& robot);

//! Whether `point` (in W) is in front of the camera at X_WC and inside its image, `margin`
//! (a fraction of the width and of the height) cut off each side.
bool InImage(const TruthScene& scene, const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& point, double margin);

//! Each object's pixels in the head camera's image at the truth's state, in `objects` order.
std::vector<int> VisiblePixels(const TruthScene& scene, const std::vector<TrueObject>& objects,
                               const std::vector<TruePose>& poses, const TrueRobot& robot);

}  // namespace simrip
