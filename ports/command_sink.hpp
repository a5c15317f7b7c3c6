// SimRip — where POST /v1/commands hands a robot command: the endpoint parses the request and
// resolves its objects in the mental model (never the plant's truth); a sink (the demo's robot)
// carries it out and answers when done. Kept abstract, as the frame sink is, so the server
// library needs neither the recorder nor the plant, and the endpoint is tested with a fake.
#pragma once

#include <array>
#include <expected>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/types.hpp"

namespace simrip {

//! The enum value whose name in `names` (in the enum's order) is `name`.
template <typename Enum, std::size_t N>
std::optional<Enum> EnumNamed(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

//! The procedures a client may ask for (control/procedures.hpp's Skills), waiting (the arm
//! holds still while time passes) and stopping the procedure that runs.
enum class CommandAction { kTouch, kLookAt, kGrasp, kLift, kPut, kWeigh, kPointAt, kRelease, kWait, kStop };

//! "touch", "look_at", "grasp", "lift", "put", "weigh", "point_at", "release", "wait", "stop".
inline constexpr std::array<std::string_view, 10> kCommandActionNames = {
    "touch", "look_at", "grasp", "lift", "put", "weigh", "point_at", "release", "wait", "stop"};

inline std::string_view ActionName(CommandAction action) {
  return kCommandActionNames[static_cast<std::size_t>(action)];
}

inline std::optional<CommandAction> ParseAction(std::string_view name) {
  return EnumNamed<CommandAction>(kCommandActionNames, name);
}

//! How fast the arm moves while carrying a command out.
enum class Manner { kSlow, kNormal, kFast };

//! "slow", "normal", "fast".
inline constexpr std::array<std::string_view, 3> kMannerNames = {"slow", "normal", "fast"};

inline std::string_view MannerName(Manner manner) { return kMannerNames[static_cast<std::size_t>(manner)]; }

inline std::optional<Manner> ParseManner(std::string_view name) { return EnumNamed<Manner>(kMannerNames, name); }

//! An object as the mental model believes it at the latest tick.
struct CommandTarget {
  ObjectId id = 0;
  Vec3 centre{};  //!< m in W
  Vec3 size{};    //!< full extents in W; a ball's diameter on each axis
  bool round = false;  //!< a ball: nothing stays on top of it
  bool operator==(const CommandTarget&) const = default;
};

//! Where put sets the held object down (docs/PLACEMENT.md gives each one's geometry).
enum class Placement {
  kPlace,        //!< its bottom centre on `point`
  kOn,           //!< centred on top of `reference`
  kNextTo,       //!< beside `reference`, on the side nearest where the held object was
  kLeftOf,       //!< beside `reference`, on its left as `viewer` sees it
  kRightOf,      //!< ... on its right
  kInFrontOf,    //!< ... on the viewer's side of it
  kBehind,       //!< ... on its far side from the viewer
  kBetween,      //!< at the midpoint of `reference` and `second_reference`
  kAwayFrom,     //!< at least 15 cm further from `reference` than where the held object was
  kOtherSideOf,  //!< where it was, mirrored through `reference` along the viewer's left-right
};

//! "place", "on", "next_to", ...: the names in /v1/commands and in the command log.
inline constexpr std::array<std::string_view, 10> kPlacementNames = {
    "place", "on", "next_to", "left_of", "right_of", "in_front_of", "behind", "between", "away_from", "other_side_of"};

inline std::string_view PlacementName(Placement placement) {
  return kPlacementNames[static_cast<std::size_t>(placement)];
}

inline std::optional<Placement> ParsePlacement(std::string_view name) {
  return EnumNamed<Placement>(kPlacementNames, name);
}

//! Whose left, right, front and back a placement means.
struct Viewer {
  Vec3 eye{};         //!< m in W: the user's head as the model believes it, or the robot's base
  bool user = false;  //!< the user's, else the robot's
  bool operator==(const Viewer&) const = default;
};

struct RobotCommand {
  CommandAction action = CommandAction::kTouch;
  //! touch, grasp, weigh: the object acted on. look_at, point_at: the object, unless `point`.
  //! lift, put, release: if given, the object the robot must be holding.
  std::optional<CommandTarget> object;
  std::optional<Vec3> point;  //!< look_at, point_at: a point instead; put (kPlace): where
  Placement placement = Placement::kPlace;     //!< put only
  std::optional<CommandTarget> reference;      //!< put, but kPlace: the other object
  std::optional<CommandTarget> second_reference;  //!< put kBetween: the second other object
  //! put kLeftOf, kRightOf, kInFrontOf, kBehind, kOtherSideOf: whose view; none, the robot's.
  std::optional<Viewer> viewer;
  //! touch, grasp, weigh, put: the other objects the model believes near where the hand goes
  //! down, so the fingers can keep clear of them (and no object is acted on under another).
  std::vector<CommandTarget> nearby;
  double height = 0.1;                         //!< lift: m to raise the grasp point
  double seconds = 0.0;                        //!< wait: how long the arm holds still
  Manner manner = Manner::kNormal;             //!< every action: how fast the arm moves
  bool operator==(const RobotCommand&) const = default;
};

//! A weighing procedure's reading.
struct Weighing {
  double value = 0.0;   //!< kg
  double spread = 0.0;  //!< kg, standard deviation over the samples
};

//! How a command the robot carried out ended. A failure (out of reach, closed on nothing) is
//! an outcome, not a refusal: the robot tried.
struct CommandOutcome {
  bool succeeded = true;
  std::string reason;   //!< why it failed; empty on success
  ObjectId object = 0;  //!< the object acted on (for lift/put/release the held one); 0 for none
  std::optional<Weighing> weight;  //!< weigh, when it succeeded
  double t_start = 0.0;  //!< episode seconds when the procedure began
  double t_end = 0.0;    //!< episode seconds when it finished
  Tick tick = 0;         //!< the model's tick whose input told it the outcome (and its events)
};

//! Why a command was not carried out: an HTTP status, the API's error code and a message.
struct CommandRefusal {
  int status = 409;
  std::string code = "robot_busy";
  std::string message;
};

//! Implementations are thread-safe: sessions on several threads call them.
class CommandSink {
 public:
  virtual ~CommandSink() = default;
  //! Blocks until the robot has carried `command` out; refuses at once when it is busy. A stop
  //! is taken while another command runs: that one ends failed, "stopped", where it is.
  virtual std::expected<CommandOutcome, CommandRefusal> Run(const RobotCommand& command) = 0;
  //! Whether time passes only while the robot acts or a client waits (simrip demo --lock-step),
  //! not with the wall clock.
  virtual bool lock_step() const { return false; }
};

}  // namespace simrip
