#include "query/object_views.hpp"

#include "world/kinematics.hpp"

namespace simrip {

ObjectView ViewOf(const ObjectState& object, double dt) {
  ObjectView view;
  view.id = object.id;
  view.properties = object.properties;
  for (int i = 0; i < 3; ++i) {
    view.position[i] = FromMicro(ToMicro(object.body.position[i]));
    view.velocity[i] = FromMicro(ToMicro(object.body.linear_velocity[i]));
  }
  view.status = object.status;
  view.last_seen = static_cast<double>(object.last_seen) * dt;
  return view;
}

ObjectView ViewOf(const ObjectRow& object, const TrackRow& row, double dt) {
  ObjectView view;
  view.id = object.id;
  view.properties = object.properties;
  for (int i = 0; i < 3; ++i) {
    view.position[i] = FromMicro(row.position_um[i]);
    view.velocity[i] = FromMicro(row.velocity_um_s[i]);
  }
  view.status = row.status;
  view.last_seen = static_cast<double>(row.last_seen) * dt;
  return view;
}

WorldView ViewOf(const WorldState& state, const WorldModel& model) {
  const double dt = model.dt_seconds();
  WorldView view;
  view.tick = state.tick;
  view.t = static_cast<double>(state.tick) * dt;
  view.objects.reserve(state.objects.size());
  for (const ObjectState& object : state.objects) view.objects.push_back(ViewOf(object, dt));
  if (state.robot) {
    const LinkPose head = ForwardKinematics(model, state.robot->joints).head;
    const Eigen::Quaterniond& q = head.orientation;
    view.robot = RobotView{*state.robot, {head.center.x(), head.center.y(), head.center.z()},
                           {q.w(), q.x(), q.y(), q.z()}};
  }
  view.user_head = state.user_head;
  return view;
}

}  // namespace simrip
