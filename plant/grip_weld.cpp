// SimRip — the finger pads' static friction as a weld.
#include "plant/grip_weld.hpp"

#include <algorithm>

#include <Eigen/Core>

namespace simrip {
namespace {

//! A pinch this share of the commanded force or more holds; below it the fingers are still
//! closing or the grip is lost.
constexpr double kHoldingShare = 0.5;

}  // namespace

double GripWeld::Pinch(const std::vector<FingerLoad>& loads, PlantObjectIndex object) {
  std::array<double, 2> force{0.0, 0.0};
  for (const FingerLoad& load : loads) {
    if (load.object == object) force[load.finger] += load.squeeze;
  }
  return std::min(force[0], force[1]);
}

bool GripWeld::Overloaded(double pinch) const {
  // Both pads bear friction up to μ times their pressure.
  const Eigen::Vector3d force(load_.f1[0], load_.f1[1], load_.f1[2]);
  return force.norm() > 2.0 * pad_friction_ * pinch;
}

void GripWeld::Update(const std::vector<FingerLoad>& loads, double commanded_force, dBodyID hand,
                      const std::vector<dBodyID>& objects) {
  const double holding = kHoldingShare * commanded_force;
  if (held_) {
    const double pinch = Pinch(loads, *held_);
    if (commanded_force <= 0.0 || pinch < holding || Overloaded(pinch)) Release();
    return;
  }
  if (commanded_force <= 0.0) return;
  for (const FingerLoad& load : loads) {
    if (Pinch(loads, load.object) < holding) continue;
    held_ = load.object;
    weld_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(weld_, objects.at(load.object), hand);
    dJointSetFixed(weld_);
    dJointSetFeedback(weld_, &load_);
    load_ = {};
    return;
  }
}

void GripWeld::Release() {
  if (weld_ != nullptr) dJointDestroy(weld_);
  weld_ = nullptr;
  held_.reset();
}

}  // namespace simrip
