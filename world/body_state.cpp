#include "world/body_state.hpp"

#include <algorithm>

namespace simrip {

BodyState ReadBody(dBodyID body) {
  BodyState state;
  std::copy_n(dBodyGetPosition(body), 3, state.position.begin());
  std::copy_n(dBodyGetQuaternion(body), 4, state.quaternion.begin());
  std::copy_n(dBodyGetRotation(body), 12, state.rotation.begin());
  std::copy_n(dBodyGetLinearVel(body), 3, state.linear_velocity.begin());
  std::copy_n(dBodyGetAngularVel(body), 3, state.angular_velocity.begin());
  return state;
}

void WriteBody(dBodyID body, const BodyState& state) {
  const auto& p = state.position;
  dBodySetPosition(body, p[0], p[1], p[2]);
  dBodySetQuaternion(body, state.quaternion.data());  // marks the body's geoms as moved
  // ODE hands out pointers into the body's own q and R; overwrite them with the stored bits.
  std::copy(state.quaternion.begin(), state.quaternion.end(),
            const_cast<dReal*>(dBodyGetQuaternion(body)));
  std::copy(state.rotation.begin(), state.rotation.end(), const_cast<dReal*>(dBodyGetRotation(body)));
  const auto& v = state.linear_velocity;
  const auto& w = state.angular_velocity;
  dBodySetLinearVel(body, v[0], v[1], v[2]);
  dBodySetAngularVel(body, w[0], w[1], w[2]);
}

}  // namespace simrip
