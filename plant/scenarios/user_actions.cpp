// SimRip — user actions: the motion sequences the built-in scenarios' hands always made.
#include "plant/scenarios/user_actions.hpp"

#include <cmath>
#include <stdexcept>

namespace simrip {
namespace {

Eigen::Vector3d Centre(const SceneObject& object) {
  return {object.position.x(), object.position.y(), object.size.z() / 2.0};
}

//! The direction from the object's centre toward the action's point, as a yaw about W's z.
double PullYaw(const SceneAction& action, const SceneObject& object) {
  return std::atan2(action.point.y() - object.position.y(), action.point.x() - object.position.x());
}

}  // namespace

UserSpec UserSeatedAt(double seat) {
  UserSpec spec;
  spec.seat_y = seat;
  spec.hand_rest.y() += seat;
  return spec;
}

Eigen::Vector3d DragHook(const UserSpec& spec, const SceneObject& object, double yaw) {
  return HandBehindBall(spec, Centre(object), object.size.z() / 2.0, yaw);
}

UserActor::UserActor(const UserSpec& spec) : spec_(spec), seat_(spec.seat_y) {}

Eigen::Vector3d UserActor::Rest() const { return spec_.hand_rest + Eigen::Vector3d(0.0, seat_ - spec_.seat_y, 0.0); }

void UserActor::Perform(const SceneAction& action, const SceneObject* object, UserScript& user) {
  using Kind = SceneAction::Kind;
  const auto named = [&]() -> const SceneObject& {
    if (object == nullptr) throw std::invalid_argument("a push or drag needs its object");
    return *object;
  };
  switch (action.kind) {
    case Kind::kUserWait:
      user.Wait(action.seconds);
      return;
    case Kind::kDrag:
      Drag(action, named(), user);
      return;
    case Kind::kPush:
      Push(action, named(), user);
      return;
    case Kind::kHover:
      user.MoveHand(action.point, 1.5).Wait(action.seconds).MoveHand(Rest(), 1.5);
      return;
    case Kind::kMoveSeat:
      user.MoveSeat(action.seat, action.seconds);
      seat_ = action.seat;
      user.MoveHand(Rest(), action.seconds);
      return;
    case Kind::kRobotWait:
    case Kind::kLookAt:
    case Kind::kWeigh:
      break;
  }
  throw std::invalid_argument("not a user action");
}

void UserActor::Drag(const SceneAction& action, const SceneObject& object, UserScript& user) const {
  const double yaw = PullYaw(action, object);
  const Eigen::Vector3d hook = DragHook(spec_, object, yaw);
  // The palm carries the object along: the hand ends as far past `point` as the hook is past the centre.
  const Eigen::Vector2d end = action.point.head<2>() + (hook.head<2>() - object.position);
  user.MoveHand(hook + Eigen::Vector3d(0.0, 0.0, 0.05), 1.5, yaw)
      .Press(1.0, 1.2)
      .Drag({end}, action.speed)
      .Lift(0.1, 0.5)
      .MoveHand(Rest(), 1.5, 0.0);
}

void UserActor::Push(const SceneAction& action, const SceneObject& object, UserScript& user) const {
  const double yaw = PullYaw(action, object);
  // The palm stays clear above the object, so only the fingers push and a ball rolls free when
  // the hand slows.
  const Eigen::Vector3d hook = HandBehindBall(spec_, Centre(object), object.size.z() / 2.0, yaw, 0.003, 0.006);
  const Eigen::Vector2d end = hook.head<2>() + (action.point.head<2>() - object.position);
  user.MoveHand(hook + Eigen::Vector3d(0.0, 0.0, 0.06), 1.5, yaw)
      .MoveHand(hook, 0.6)
      .Drag({end}, action.speed)
      .Lift(0.1, 0.4)
      .MoveHand(Rest(), 1.2, 0.0);
}

}  // namespace simrip
