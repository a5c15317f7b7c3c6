// SimRip — what the mental model notices as it steps.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "world/types.hpp"

namespace simrip {

enum class EventType : std::uint8_t {
  kAppeared = 0,
  kEnteredView = 1,
  kLeftView = 2,
  kOccluded = 3,
  kDisappeared = 4,
  kStartedMoving = 5,
  kStoppedMoving = 6,
  kCollided = 7,
  kUserMoved = 8,
  // What the robot did to an object, from its own procedures (proprioception, not vision).
  kGrasped = 9,
  kReleased = 10,
  kTouched = 11,
  kWeighed = 12,
  kMovedByUser = 13,  //!< the user's hand carried or pushed it (once per carry, until it rests)
};

struct Event {
  Tick tick = 0;
  EventType type = EventType::kAppeared;
  ObjectId object = 0;  //!< 0 when the event concerns no object (user_moved)
  ObjectId other = 0;   //!< the second object of a collision, else 0
  bool operator==(const Event&) const = default;
};

std::string_view EventTypeName(EventType type);
std::optional<EventType> ParseEventType(std::string_view name);
//! Every type's name, in the enumeration's order.
std::span<const std::string_view> EventTypeNames();

}  // namespace simrip
