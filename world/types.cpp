#include "world/types.hpp"

#include <charconv>

namespace simrip {

std::string_view ShapeName(Shape shape) { return shape == Shape::kBall ? "ball" : "block"; }

std::optional<Shape> ParseShape(std::string_view name) {
  if (name == "ball") return Shape::kBall;
  if (name == "block") return Shape::kBlock;
  return std::nullopt;
}

std::string_view StatusName(ObjectStatus status) {
  switch (status) {
    case ObjectStatus::kVisible: return "visible";
    case ObjectStatus::kOutOfView: return "out_of_view";
    case ObjectStatus::kOccluded: return "occluded";
    case ObjectStatus::kGone: return "gone";
  }
  return "unknown";
}

std::string FormatObjectId(ObjectId id) {
  std::string text = std::to_string(id);
  text.insert(text.begin(), 'o');
  return text;
}

std::optional<ObjectId> ParseObjectId(std::string_view text) {
  if (text.size() < 2 || text.size() > 11 || text[0] != 'o') return std::nullopt;
  ObjectId id = 0;
  const char* first = text.data() + 1;
  const char* last = text.data() + text.size();
  auto [end, error] = std::from_chars(first, last, id);
  if (error != std::errc() || end != last) return std::nullopt;
  return id;
}

}  // namespace simrip
