// SimRip — what the parts of scene_file.cpp share: the format's limits and field names, the
// Failure that reading and checking throw (one per file, the first found, turned into a
// SceneError by the public functions), and the message builders. Internal to the scene files.
#pragma once

#include <array>
#include <charconv>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "plant/scenarios/scene_file.hpp"

namespace simrip::scene_format {

// Ordered, so a written scene keeps its fields in a readable order and the first unknown
// field reported is the first one in the file.
using Json = nlohmann::ordered_json;
using Kind = SceneAction::Kind;

inline constexpr double kTableHalfX = 0.45;
inline constexpr double kTableHalfY = 0.6;
inline constexpr double kMaxSeat = 0.6;
inline constexpr double kMaxSceneSeconds = 100000.0;
inline constexpr double kMinSize = 0.01;
inline constexpr double kMaxSize = 0.2;
inline constexpr double kMaxMass = 5.0;
inline constexpr double kMaxLaunchSpeed = 5.0;
inline constexpr double kMaxHandSpeed = 2.0;
inline constexpr double kPushOffReach = 0.15;  //!< m past the table's edge a push may end: off the table
inline constexpr double kMinHandMove = 0.01;     //!< m a push or drag must move its object
inline constexpr double kMaxSlantDegrees = 5.0;  //!< how far off an axis a push or drag may run
inline constexpr double kMaxActionSeconds = 1000.0;
inline constexpr double kPointBoxHalf = 1.5;  //!< |x|, |y| of a point to look at or hover over
inline constexpr double kPointBoxTop = 1.5;   //!< its z runs from the table top to this
inline constexpr double kDefaultPushSpeed = 0.35;
inline constexpr double kDefaultDragSpeed = 0.15;
inline constexpr std::size_t kMaxObjects = 64;
inline constexpr std::size_t kMaxActions = 256;
inline constexpr std::size_t kMaxNameLength = 100;
inline constexpr std::size_t kMaxDescriptionLength = 500;
inline constexpr std::size_t kQuotedTextLimit = 40;  //!< characters of a file's text echoed in a reason
inline constexpr std::size_t kListedNamesLimit = 8;  //!< object names listed when a script names none of them

inline constexpr std::array<std::string_view, 5> kColourNames{"red", "green", "blue", "yellow", "purple"};

inline constexpr std::string_view kSceneFields[] = {"name",          "description", "seconds", "user",   "robot", "light",
                                                    "light_changes", "camera",      "objects", "script"};
inline constexpr std::string_view kLightFields[] = {"toward",   "ambient",   "shadows", "softness",
                                                    "specular", "shininess", "colour"};
inline constexpr std::string_view kLightChangeFields[] = {"at",       "toward",    "ambient", "shadows",
                                                          "softness", "specular", "shininess", "colour"};
inline constexpr std::string_view kCameraFields[] = {"exposure_drift", "white_balance_drift", "drift_period"};
inline constexpr std::size_t kMaxLightChanges = 64;
inline constexpr double kMaxDrift = 0.5;  //!< a camera's exposure or white balance wanders at most ±50%
inline constexpr std::string_view kUserFields[] = {"seat"};
inline constexpr std::string_view kRobotFields[] = {"look_at"};
inline constexpr std::string_view kScriptFields[] = {"user", "robot"};
inline constexpr std::string_view kObjectFields[] = {"name", "shape", "size", "color", "colour", "mass", "position",
                                              "velocity"};
inline constexpr std::string_view kWaitFields[] = {"action", "at", "seconds"};
inline constexpr std::string_view kMoveObjectFields[] = {"action", "at", "object", "to", "speed", "amid_commands"};
inline constexpr std::string_view kHoverFields[] = {"action", "at", "point", "seconds", "amid_commands"};
inline constexpr std::string_view kMoveSeatFields[] = {"action", "at", "seat", "seconds", "amid_commands"};
inline constexpr std::string_view kLookAtFields[] = {"action", "at", "point"};
inline constexpr std::string_view kWeighFields[] = {"action", "at", "object"};

//! One action as the file spells it: its name in an actor's list and the fields it takes.
struct ActionForm {
  std::string_view name;
  Kind kind;
  std::span<const std::string_view> fields;
};
inline constexpr ActionForm kUserForms[] = {{"wait", Kind::kUserWait, kWaitFields},
                                     {"push", Kind::kPush, kMoveObjectFields},
                                     {"drag", Kind::kDrag, kMoveObjectFields},
                                     {"hover", Kind::kHover, kHoverFields},
                                     {"move_seat", Kind::kMoveSeat, kMoveSeatFields}};
inline constexpr ActionForm kRobotForms[] = {{"wait", Kind::kRobotWait, kWaitFields},
                                      {"look_at", Kind::kLookAt, kLookAtFields},
                                      {"weigh", Kind::kWeigh, kWeighFields}};

struct Failure {
  SceneError error;
};

[[noreturn]] inline void Fail(std::string field, std::string reason) {
  throw Failure{{std::move(field), std::move(reason)}};
}

// Appends the parts: messages are built this way, not as "literal" + std::string chains,
// which GCC 12 warns about falsely (-Wrestrict).
inline std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view part : parts) text += part;
  return text;
}

//! Six significant digits: exact for the numbers people write, short for computed ones.
inline std::string Num(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return {buffer.data(), result.ptr};
}

inline std::string Num(std::size_t value) { return std::to_string(value); }

//! At most kQuotedTextLimit bytes of `text`, cut between UTF-8 characters, "…" marking a cut.
inline std::string Shortened(std::string_view text) {
  if (text.size() <= kQuotedTextLimit) return std::string(text);
  std::size_t end = kQuotedTextLimit;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // a continuation byte
  return Cat({text.substr(0, end), "…"});
}

inline std::string Quoted(std::string_view text) { return Cat({"'", Shortened(text), "'"}); }

inline std::string Joined(std::span<const std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

inline std::string Point(const Eigen::Vector3d& p) { return Cat({"(", Num(p.x()), ", ", Num(p.y()), ", ", Num(p.z()), ")"}); }

inline std::string Field(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : Cat({path, ".", key});
}

inline std::string Index(std::string_view path, std::size_t i) { return Cat({path, "[", Num(i), "]"}); }

inline std::string_view ShapeName(PlantShape shape) { return shape == PlantShape::kBall ? "ball" : "block"; }

//! The scene a parsed file describes, every field read with its type and form checked.
Scene ReadScene(const Json& root, std::string_view default_name);
//! The text as JSON: a syntax error or a key given twice is a Failure with line and column.
Json ParsedJson(std::string_view text);
//! ValidateScene's checks, the first failure thrown.
void CheckScene(const Scene& scene);
//! The scene as scene-file JSON.
Json SceneJson(const Scene& scene);

}  // namespace simrip::scene_format
