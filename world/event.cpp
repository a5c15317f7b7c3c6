#include "world/event.hpp"

#include <array>

namespace simrip {
namespace {
constexpr std::array<std::string_view, 14> kNames = {
    "appeared",       "entered_view",   "left_view", "occluded",  "disappeared",
    "started_moving", "stopped_moving", "collided",  "user_moved", "grasped",
    "released",       "touched",        "weighed",   "moved_by_user"};
}  // namespace

std::string_view EventTypeName(EventType type) { return kNames.at(static_cast<std::size_t>(type)); }

std::span<const std::string_view> EventTypeNames() { return kNames; }

std::optional<EventType> ParseEventType(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<EventType>(i);
  }
  return std::nullopt;
}

}  // namespace simrip
