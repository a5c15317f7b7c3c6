#include "query/object_views.hpp"

#include "robot/kinematics.hpp"
#include "world/self_image.hpp"

namespace simrip {

ObjectView ViewOf(const ObjectState& object, const EpisodeClock& clock) {
  ObjectView view;
  view.id = object.id;
  view.properties = object.properties;
  for (int i = 0; i < 3; ++i) {
    view.position[i] = FromMicro(ToMicro(object.body.position[i]));
    view.velocity[i] = FromMicro(ToMicro(object.body.linear_velocity[i]));
  }
  view.status = object.status;
  view.last_seen = clock.SecondsOf(object.last_seen);
  view.weight = object.weight;
  return view;
}

ObjectView ViewOf(const ObjectRow& object, const TrackRow& row, const EpisodeClock& clock) {
  ObjectView view;
  view.id = object.id;
  view.properties = object.properties;
  for (int i = 0; i < 3; ++i) {
    view.position[i] = FromMicro(row.position_um[i]);
    view.velocity[i] = FromMicro(row.velocity_um_s[i]);
  }
  view.status = row.status;
  view.last_seen = clock.SecondsOf(row.last_seen);
  return view;
}

WorldView ViewOf(const WorldState& state, const WorldModel& model) {
  const EpisodeClock clock(model.dt);
  WorldView view;
  view.tick = state.tick;
  view.t = clock.SecondsOf(state.tick);
  view.objects.reserve(state.objects.size());
  for (const ObjectState& object : state.objects) view.objects.push_back(ViewOf(object, clock));
  if (state.robot) {
    const Eigen::Isometry3d X_WH = ForwardKinematics(SelfImageArm(model), SensedAngles(*state.robot)).X_WH;
    const Eigen::Vector3d& p = X_WH.translation();
    const Eigen::Quaterniond q(X_WH.linear());
    view.robot = RobotView{*state.robot, {p.x(), p.y(), p.z()}, {q.w(), q.x(), q.y(), q.z()}, state.held};
  }
  view.user_head = state.user_head;
  return view;
}

}  // namespace simrip
