#include "evaluation/reach.hpp"

#include <algorithm>

#include "control/procedures.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {

bool ReachableFromAbove(const ArmModel& arm, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, ReachAct act) {
  const SkillOptions skill;
  IkOptions search;
  search.restarts = 64;
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  const auto with_hover = [&](const ReachTarget& at) {
    ReachTarget hover = at;
    hover.position.z() += skill.hover;
    const JointVector start = JointVector::Zero();
    return SolveReach(arm, at, start, search).ok() && SolveReach(arm, hover, start, search).ok();
  };
  if (act == ReachAct::kTouch) {
    return with_hover({centre + Eigen::Vector3d(0.0, 0.0, size.z() / 2.0), down, {}, arm.gripper.finger_size.z() / 2.0});
  }
  const double grasp_z = std::max(centre.z(), arm.gripper.finger_size.z() / 2.0 + skill.fingertip_clearance);
  const Eigen::Vector3d at(centre.x(), centre.y(), grasp_z);
  return with_hover({at, down, Eigen::Vector3d::UnitY(), 0.0}) || with_hover({at, down, Eigen::Vector3d::UnitX(), 0.0});
}

}  // namespace simrip
