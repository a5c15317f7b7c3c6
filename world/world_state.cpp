#include "world/world_state.hpp"

#include <algorithm>

namespace simrip {

const ObjectState* WorldState::Find(ObjectId id) const {
  auto it = std::lower_bound(objects.begin(), objects.end(), id,
                             [](const ObjectState& o, ObjectId key) { return o.id < key; });
  return (it != objects.end() && it->id == id) ? &*it : nullptr;
}

}  // namespace simrip
