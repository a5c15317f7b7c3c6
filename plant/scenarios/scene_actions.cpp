// SimRip — script action builders.
#include "plant/scenarios/scene_actions.hpp"

#include <utility>

namespace simrip {
namespace {

SceneAction Action(SceneAction::Kind kind, double at) {
  SceneAction action;
  action.kind = kind;
  action.at = at;
  return action;
}

SceneAction MoveObject(SceneAction::Kind kind, std::string object, const Eigen::Vector2d& to, double speed,
                       double at) {
  SceneAction action = Action(kind, at);
  action.object = std::move(object);
  action.point = Eigen::Vector3d(to.x(), to.y(), 0.0);
  action.speed = speed;
  return action;
}

}  // namespace

SceneAction UserWait(double seconds, double at) {
  SceneAction action = Action(SceneAction::Kind::kUserWait, at);
  action.seconds = seconds;
  return action;
}

SceneAction Push(std::string object, const Eigen::Vector2d& to, double speed, double at) {
  return MoveObject(SceneAction::Kind::kPush, std::move(object), to, speed, at);
}

SceneAction Drag(std::string object, const Eigen::Vector2d& to, double speed, double at) {
  return MoveObject(SceneAction::Kind::kDrag, std::move(object), to, speed, at);
}

SceneAction Hover(const Eigen::Vector3d& point, double seconds, double at) {
  SceneAction action = Action(SceneAction::Kind::kHover, at);
  action.point = point;
  action.seconds = seconds;
  return action;
}

SceneAction MoveSeat(double seat, double seconds, double at) {
  SceneAction action = Action(SceneAction::Kind::kMoveSeat, at);
  action.seat = seat;
  action.seconds = seconds;
  return action;
}

SceneAction RobotWait(double seconds, double at) {
  SceneAction action = Action(SceneAction::Kind::kRobotWait, at);
  action.seconds = seconds;
  return action;
}

SceneAction LookAt(const Eigen::Vector3d& point, double at) {
  SceneAction action = Action(SceneAction::Kind::kLookAt, at);
  action.point = point;
  return action;
}

SceneAction Weigh(std::string object, double at) {
  SceneAction action = Action(SceneAction::Kind::kWeigh, at);
  action.object = std::move(object);
  return action;
}

}  // namespace simrip
