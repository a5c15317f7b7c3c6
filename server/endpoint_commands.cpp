// SimRip — POST /v1/commands: parsing the command, resolving its objects in the model,
// handing it to the robot and encoding the outcome.
#include "server/endpoint_commands.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "query/episode_clock.hpp"
#include "server/endpoint_support.hpp"
#include "server/weight_category.hpp"

namespace simrip {
namespace {

using nlohmann::json;

//! The highest lift the endpoint passes on: beyond it the arm leaves its workspace anyway.
constexpr double kMaxLift = 0.3;
//! The longest wait one command asks for: ten minutes of episode time.
constexpr double kMaxWait = 600.0;
//! m from where the hand goes down within which other objects are passed on for the fingers'
//! room: wider than an open hand's reach beside any token.
constexpr double kNearbyRadius = 0.25;

//! The fields each action takes besides "action".
std::span<const std::string_view> FieldsOf(CommandAction action) {
  static constexpr std::string_view kObject[] = {"object"};
  static constexpr std::string_view kAim[] = {"object", "point"};
  static constexpr std::string_view kLift[] = {"object", "height"};
  static constexpr std::string_view kPut[] = {"object", "place",  "on",        "next_to",   "left_of",       "right_of",
                                              "in_front_of", "behind", "between", "away_from", "other_side_of", "viewer"};
  static constexpr std::string_view kWait[] = {"seconds"};
  switch (action) {
    case CommandAction::kTouch:
    case CommandAction::kGrasp:
    case CommandAction::kWeigh:
    case CommandAction::kRelease: return kObject;
    case CommandAction::kLookAt:
    case CommandAction::kPointAt: return kAim;
    case CommandAction::kLift: return kLift;
    case CommandAction::kPut: return kPut;
    case CommandAction::kWait: return kWait;
    case CommandAction::kStop: return {};
  }
  return {};
}

//! What went wrong parsing or resolving: either a response to send or the value.
template <typename T>
using Parsed = std::expected<T, Response>;

Parsed<Vec3> ParsePoint(const json& body, std::string_view field) {
  // nlohmann's parser takes no NaN or infinity, so three numbers are three finite ones.
  const std::optional<Vec3> point = JsonVec3(body[std::string(field)]);
  if (!point) {
    return std::unexpected(BadRequest(std::string(field) + " must be [x, y, z]: three finite numbers, metres in the table frame"));
  }
  return *point;
}

CommandTarget TargetOf(const ObjectView& object) {
  CommandTarget target;
  target.id = object.id;
  target.centre = object.position;
  const ObjectProperties& p = object.properties;
  target.size = p.shape == Shape::kBall ? Vec3{2 * p.radius, 2 * p.radius, 2 * p.radius} : p.size;
  target.round = p.shape == Shape::kBall;
  return target;
}

//! The object named by `field`, as the model believes it now; a gone one is refused.
Parsed<CommandTarget> ResolveObject(const json& body, std::string_view field, const QueryService& service) {
  const json& value = body[std::string(field)];
  if (!value.is_string()) {
    return std::unexpected(BadRequest(std::string(field) + " must be an object id such as \"o3\" (see /v1/objects)"));
  }
  const QueryResult<ObjectId> id = ParseId(value.get<std::string>());
  if (!id) return std::unexpected(ErrorResponse(id.error()));
  const QueryResult<ObjectAtTime> found = service.ObjectAt(*id, TimeSpec::Latest());
  if (!found) return std::unexpected(ErrorResponse(found.error()));
  const ObjectView& object = found->object;
  if (object.status == ObjectStatus::kGone) {
    return std::unexpected(ErrorResponse(409, "object_gone",
                                         FormatObjectId(*id) + " is gone from the model (last seen at t=" +
                                             FormatSeconds(object.last_seen) +
                                             "); the robot acts only on objects it believes present, see /v1/objects"));
  }
  return TargetOf(object);
}

//! The objects present in the model within `radius` of `where` on the table, but for the
//! command's own and the one in the hand.
Parsed<std::vector<CommandTarget>> NearbyObjects(const RobotCommand& command, const Vec3& where, double radius,
                                                 const QueryService& service) {
  const QueryResult<WorldView> world = service.WorldAt(TimeSpec::Latest());
  if (!world) return std::unexpected(ErrorResponse(world.error()));
  const auto named = [&](ObjectId id) {
    const auto is = [id](const std::optional<CommandTarget>& target) { return target && target->id == id; };
    return is(command.object) || is(command.reference) || is(command.second_reference) ||
           (world->robot && world->robot->holding == id);
  };
  std::vector<CommandTarget> nearby;
  for (const ObjectView& object : world->objects) {
    const double dx = object.position[0] - where[0];
    const double dy = object.position[1] - where[1];
    if (object.status == ObjectStatus::kGone || named(object.id) || std::hypot(dx, dy) > radius) continue;
    nearby.push_back(TargetOf(object));
  }
  return nearby;
}

//! `command` with the objects near where the hand goes down (touch, grasp, weigh, put).
Parsed<RobotCommand> WithNearby(RobotCommand command, const QueryService& service) {
  const CommandAction a = command.action;
  const bool goes_down = a == CommandAction::kGrasp || a == CommandAction::kWeigh || a == CommandAction::kPut ||
                         a == CommandAction::kTouch;
  if (!goes_down) return command;
  const Vec3 where = command.reference ? command.reference->centre : command.point ? *command.point : command.object->centre;
  // A put may go a long way from its reference (away from it, to its other side): every
  // object on the table counts.
  const double radius = a == CommandAction::kPut ? std::numeric_limits<double>::infinity() : kNearbyRadius;
  auto nearby = NearbyObjects(command, where, radius, service);
  if (!nearby) return std::unexpected(nearby.error());
  command.nearby = std::move(*nearby);
  return command;
}

//! A number within (0, `most`]; `what` says so in the refusal ("metres in (0, 0.3]").
Parsed<double> ParsePositive(const json& body, std::string_view field, double most, std::string_view what) {
  const json& value = body[std::string(field)];
  if (!value.is_number() || !(value.get<double>() > 0.0) || value.get<double>() > most) {
    return std::unexpected(BadRequest(std::string(field) + " must be a number of " + std::string(what)));
  }
  return value.get<double>();
}

//! Whose view a sided placement takes: "viewer" if given, else the user's once the model has
//! seen the user, else the robot's.
Parsed<std::optional<Viewer>> ParseViewer(const json& body, const QueryService& service) {
  const QueryResult<WorldView> world = service.WorldAt(TimeSpec::Latest());
  if (!world) return std::unexpected(ErrorResponse(world.error()));
  std::string who = world->user_head ? "user" : "robot";
  if (body.contains("viewer")) {
    const json& viewer = body["viewer"];
    if (!viewer.is_string() || (viewer != "user" && viewer != "robot")) {
      return std::unexpected(BadRequest("viewer must be \"user\" or \"robot\": whose left, right, front and back"));
    }
    who = viewer.get<std::string>();
  }
  if (who == "robot") return std::optional<Viewer>{};
  if (!world->user_head) {
    return std::unexpected(ErrorResponse(409, "user_unseen",
                                         "the model has not seen the user, so it knows no user's view; "
                                         "use \"viewer\":\"robot\" or let the user be seen first"));
  }
  return std::optional<Viewer>{Viewer{*world->user_head, true}};
}

//! The two distinct objects "between" names: ["o2", "o3"].
Parsed<std::array<CommandTarget, 2>> ResolvePair(const json& body, const QueryService& service) {
  const json& pair = body["between"];
  const auto is_id = [](const json& value) { return value.is_string(); };
  if (!pair.is_array() || pair.size() != 2 || !std::ranges::all_of(pair, is_id) || pair[0] == pair[1]) {
    return std::unexpected(BadRequest("between must be two different object ids, such as [\"o2\", \"o3\"]"));
  }
  std::array<CommandTarget, 2> targets;
  for (std::size_t i = 0; i < 2; ++i) {
    auto target = ResolveObject(json{{"id", pair[i]}}, "id", service);
    if (!target) return std::unexpected(target.error());
    targets[i] = *target;
  }
  return targets;
}

//! A put's placement: its kind, the objects it is relative to and, where it takes sides,
//! whose view. Put takes no object as its own reference.
Parsed<RobotCommand> WithPlacement(RobotCommand command, const json& body, const QueryService& service) {
  const auto field = std::ranges::find_if(kPlacementNames, [&](std::string_view name) { return body.contains(std::string(name)); });
  command.placement = *ParsePlacement(*field);
  if (command.placement == Placement::kPlace) return command;
  if (command.placement == Placement::kBetween) {
    auto pair = ResolvePair(body, service);
    if (!pair) return std::unexpected(pair.error());
    command.reference = (*pair)[0];
    command.second_reference = (*pair)[1];
  } else {
    auto reference = ResolveObject(body, *field, service);
    if (!reference) return std::unexpected(reference.error());
    command.reference = *reference;
  }
  if (!command.object) {
    // The held object, so the placement knows its shape; holding nothing, the robot refuses.
    const QueryResult<WorldView> world = service.WorldAt(TimeSpec::Latest());
    if (!world) return std::unexpected(ErrorResponse(world.error()));
    for (const ObjectView& object : world->objects) {
      if (world->robot && world->robot->holding == object.id) command.object = TargetOf(object);
    }
  }
  const auto names = [&](const std::optional<CommandTarget>& other) { return command.object && other && other->id == command.object->id; };
  if (names(command.reference) || names(command.second_reference)) {
    return std::unexpected(BadRequest("put cannot place " + FormatObjectId(command.object->id) + " relative to itself"));
  }
  const Placement p = command.placement;
  const bool sided = p == Placement::kLeftOf || p == Placement::kRightOf || p == Placement::kInFrontOf ||
                     p == Placement::kBehind || p == Placement::kOtherSideOf;
  if (!sided) {
    if (body.contains("viewer")) return std::unexpected(BadRequest("viewer is taken only by left_of, right_of, in_front_of, behind and other_side_of"));
    return command;
  }
  auto viewer = ParseViewer(body, service);
  if (!viewer) return std::unexpected(viewer.error());
  command.viewer = *viewer;
  return command;
}

Parsed<RobotCommand> ParseCommand(const json& body, const QueryService& service) {
  if (!body.contains("action") || !body["action"].is_string()) {
    return std::unexpected(BadRequest("action is required: a string, one of " + JoinedNames(kCommandActionNames)));
  }
  const std::string name = body["action"].get<std::string>();
  const std::optional<CommandAction> action = ParseAction(name);
  if (!action) {
    return std::unexpected(BadRequest("action '" + name.substr(0, 40) + "' is unknown; use one of " + JoinedNames(kCommandActionNames)));
  }
  const std::span<const std::string_view> fields = FieldsOf(*action);
  std::vector<std::string_view> taken{"action"};
  taken.insert(taken.end(), fields.begin(), fields.end());
  taken.push_back("manner");  // every action moves the arm
  if (const std::optional<std::string> key = UnknownField(body, taken)) {
    return std::unexpected(BadRequest("field '" + key->substr(0, 40) + "' is not taken by " + name + "; it takes " +
                                      JoinedNames(taken)));
  }
  RobotCommand command;
  command.action = *action;
  const auto has = [&](std::string_view field) { return body.contains(std::string(field)); };
  if (has("manner")) {
    const json& manner = body["manner"];
    const std::optional<Manner> parsed = manner.is_string() ? ParseManner(manner.get<std::string>()) : std::nullopt;
    if (!parsed) return std::unexpected(BadRequest("manner must be one of " + JoinedNames(kMannerNames)));
    command.manner = *parsed;
  }
  const bool needs_object = *action == CommandAction::kTouch || *action == CommandAction::kGrasp ||
                            *action == CommandAction::kWeigh;
  if (needs_object && !has("object")) {
    return std::unexpected(BadRequest("object is required for " + name + ": an id such as \"o3\""));
  }
  const bool aims = *action == CommandAction::kLookAt || *action == CommandAction::kPointAt;
  if (aims && has("object") == has("point")) {
    return std::unexpected(BadRequest(name + " takes exactly one of object (an id) and point ([x, y, z])"));
  }
  if (*action == CommandAction::kPut) {
    const auto given = std::ranges::count_if(kPlacementNames, [&](std::string_view field) { return has(field); });
    if (given != 1) {
      return std::unexpected(BadRequest("put takes exactly one of place ([x, y, z]: where the object's bottom goes), "
                                        "between ([id, id]) and " + JoinedNames(std::span(kPlacementNames).subspan(1)) +
                                        " (an id; see docs/PLACEMENT.md)"));
    }
  }
  // Syntax before the model: a malformed field is a 400 whatever the model holds.
  std::optional<Vec3> point;
  if (has("point") || has("place")) {
    auto parsed = ParsePoint(body, has("point") ? "point" : "place");
    if (!parsed) return std::unexpected(parsed.error());
    point = *parsed;
  }
  if (*action == CommandAction::kWait && !has("seconds")) {
    return std::unexpected(BadRequest("seconds is required for wait: how long time passes, in (0, 600]"));
  }
  if (has("height")) {
    const Parsed<double> height = ParsePositive(body, "height", kMaxLift, "metres in (0, 0.3]");
    if (!height) return std::unexpected(height.error());
    command.height = *height;
  }
  if (has("seconds")) {
    const Parsed<double> seconds = ParsePositive(body, "seconds", kMaxWait, "seconds in (0, 600]");
    if (!seconds) return std::unexpected(seconds.error());
    command.seconds = *seconds;
  }
  if (has("object")) {
    auto object = ResolveObject(body, "object", service);
    if (!object) return std::unexpected(object.error());
    command.object = *object;
  }
  command.point = point;
  if (*action == CommandAction::kPut) {
    auto placed = WithPlacement(std::move(command), body, service);
    if (!placed) return std::unexpected(placed.error());
    command = std::move(*placed);
  }
  return WithNearby(std::move(command), service);
}

json OutcomeJson(const RobotCommand& command, const CommandOutcome& outcome) {
  json answer = {{"action", ActionName(command.action)},
                 {"manner", MannerName(command.manner)},
                 {"object", outcome.object != 0 ? json(FormatObjectId(outcome.object)) : json(nullptr)},
                 {"outcome", outcome.succeeded ? "succeeded" : "failed"},
                 {"t_start", outcome.t_start},
                 {"t_end", outcome.t_end},
                 {"tick", outcome.tick}};
  if (!outcome.succeeded) answer["reason"] = outcome.reason;
  if (outcome.weight) {
    answer["weight"] = {{"value", outcome.weight->value},
                        {"spread", outcome.weight->spread},
                        {"category", WeightCategory(outcome.weight->value)}};
  }
  return answer;
}

}  // namespace

Response CommandsEndpoint(const Request& request, const QueryService& service, const HandlerOptions& options) {
  if (options.commands == nullptr) {
    return ErrorResponse(404, "not_found",
                         "this server drives no robot; POST /v1/commands is served by 'simrip demo' with a tabletop scenario");
  }
  if (!HasToken(request, options.token)) return Unauthorized("POST /v1/commands");
  const json body = json::parse(request.body, nullptr, false);
  if (body.is_discarded() || !body.is_object()) {
    return BadRequest("the body must be a JSON object such as {\"action\":\"touch\",\"object\":\"o3\"}");
  }
  const Parsed<RobotCommand> command = ParseCommand(body, service);
  if (!command) return command.error();
  const auto outcome = options.commands->Run(*command);
  if (!outcome) return ErrorResponse(outcome.error().status, outcome.error().code, outcome.error().message);
  return JsonResponse(200, OutcomeJson(*command, *outcome));
}

}  // namespace simrip
