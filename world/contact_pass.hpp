// SimRip — one tick's collision pass of the mental model: pairs collided and turned into
// contact joints in key order (world/ordered_pairs.hpp), so a restored world repeats it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <ode/ode.h>

#include "world/ordered_pairs.hpp"
#include "world/world_model.hpp"

namespace simrip {

namespace GeomKey {
inline constexpr std::uint64_t kTable = 1;
inline constexpr std::uint64_t kFloor = 2;
inline constexpr std::uint64_t kFirstLink = 3;
inline constexpr std::uint64_t kHead = kFirstLink + kJointCount;
inline constexpr std::uint64_t kUser = kHead + 1;
inline constexpr std::uint64_t kFirstObject = 1000;
inline std::uint64_t ForObject(ObjectId id) { return kFirstObject + id; }
}  // namespace GeomKey

struct ObjectTouch {
  std::pair<ObjectId, ObjectId> pair;  //!< smaller id first
  double normal_speed = 0.0;           //!< closing speed along the contact normal, m/s
};

class ContactPass {
 public:
  ContactPass(dWorldID world, dSpaceID space, dJointGroupID group, const WorldModel& model);

  //! Finds contacts and adds their joints to the group.
  void Run();

  const std::vector<ObjectTouch>& object_touches() const { return touches_; }
  //! The object pairs touching this tick, sorted, for next tick's "new contact" test.
  std::vector<std::pair<ObjectId, ObjectId>> touching_pairs() const;

 private:
  //! Whether the pair touches.
  bool Collide(const GeomPair& pair);

  dWorldID world_;
  dSpaceID space_;
  dJointGroupID group_;
  const WorldModel& model_;
  std::vector<ObjectTouch> touches_;
};

}  // namespace simrip
