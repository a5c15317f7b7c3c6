// SimRip — the mental model's vocabulary: ids, ticks, shapes, colours, statuses.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace simrip {

using Tick = std::int64_t;       //!< integer time: the number of steps since the episode began
using ObjectId = std::uint32_t;  //!< small integer id on hot paths; "o7" only at the edges
using Vec3 = std::array<double, 3>;

enum class Shape : std::uint8_t { kBall = 0, kBlock = 1 };

//! Object permanence: what the model believes about an object's visibility.
enum class ObjectStatus : std::uint8_t { kVisible = 0, kOutOfView = 1, kOccluded = 2, kGone = 3 };

struct Color {
  std::string name;
  std::array<std::uint8_t, 3> rgb{};
  bool operator==(const Color&) const = default;
};

//! What perception says an object is: fixed for the object's life unless re-observed.
struct ObjectProperties {
  Shape shape = Shape::kBall;
  double radius = 0.0;   //!< balls
  Vec3 size{};           //!< blocks: full edge lengths
  Color color;
  double mass = 0.1;
  bool operator==(const ObjectProperties&) const = default;
};

std::string_view ShapeName(Shape shape);
std::optional<Shape> ParseShape(std::string_view name);
std::string_view StatusName(ObjectStatus status);

//! "o7" <-> 7; ParseObjectId rejects anything but 'o' followed by decimal digits.
std::string FormatObjectId(ObjectId id);
std::optional<ObjectId> ParseObjectId(std::string_view text);

}  // namespace simrip
