#include "tabletop/command_log.hpp"

#include <array>

#include <nlohmann/json.hpp>

namespace simrip {
namespace {

using nlohmann::json;

json TargetJson(const CommandTarget& target) {
  json value = {{"id", target.id}, {"centre", target.centre}, {"size", target.size}};
  if (target.round) value["round"] = true;
  return value;
}

CommandTarget TargetOf(const json& value) {
  return {value.at("id").get<ObjectId>(), value.at("centre").get<Vec3>(), value.at("size").get<Vec3>(),
          value.value("round", false)};  // logs from before balls were marked have no "round"
}

Placement PlacementOf(const std::string& name) {
  const std::optional<Placement> placement = ParsePlacement(name);
  if (!placement) throw std::invalid_argument("unknown placement '" + name + "'");
  return *placement;
}

//! The refusal an outcome's JSON records, if it is one.
std::optional<CommandRefusal> RefusalInJson(const std::string& outcome) {
  const json value = json::parse(outcome, nullptr, false);
  if (!value.is_object() || !value.contains("refused")) return std::nullopt;
  return CommandRefusal{409, value.value("refused", ""), value.value("reason", "")};
}

RobotCommand ReadCommand(const json& value) {
  RobotCommand command;
  const auto action = ParseAction(value.at("action").get<std::string>());
  const auto manner = ParseManner(value.at("manner").get<std::string>());
  if (!action || !manner) throw std::invalid_argument("unknown action or manner");
  command.action = *action;
  command.manner = *manner;
  if (value.contains("object")) command.object = TargetOf(value.at("object"));
  if (value.contains("point")) command.point = value.at("point").get<Vec3>();
  command.placement = PlacementOf(value.at("placement").get<std::string>());
  if (value.contains("reference")) command.reference = TargetOf(value.at("reference"));
  if (value.contains("second_reference")) command.second_reference = TargetOf(value.at("second_reference"));
  if (value.contains("viewer")) {
    const json& viewer = value.at("viewer");
    command.viewer = Viewer{viewer.at("eye").get<Vec3>(), viewer.at("user").get<bool>()};
  }
  if (value.contains("nearby")) {
    for (const json& other : value.at("nearby")) command.nearby.push_back(TargetOf(other));
  }
  command.height = value.at("height").get<double>();
  command.seconds = value.at("seconds").get<double>();
  return command;
}

}  // namespace

std::string CommandToJson(const RobotCommand& command, bool scripted) {
  json value = {{"action", ActionName(command.action)},
                {"manner", MannerName(command.manner)},
                {"placement", PlacementName(command.placement)},
                {"height", command.height},
                {"seconds", command.seconds}};
  if (command.object) value["object"] = TargetJson(*command.object);
  if (command.point) value["point"] = *command.point;
  if (command.reference) value["reference"] = TargetJson(*command.reference);
  if (command.second_reference) value["second_reference"] = TargetJson(*command.second_reference);
  if (command.viewer) value["viewer"] = {{"eye", command.viewer->eye}, {"user", command.viewer->user}};
  if (!command.nearby.empty()) {
    json& nearby = value["nearby"] = json::array();
    for (const CommandTarget& other : command.nearby) nearby.push_back(TargetJson(other));
  }
  if (scripted) value["by"] = "script";
  return value.dump();
}

std::expected<RobotCommand, std::string> CommandFromJson(const std::string& text) {
  const json value = json::parse(text, nullptr, false);
  if (value.is_discarded() || !value.is_object()) return std::unexpected("not a JSON object");
  try {
    return ReadCommand(value);
  } catch (const std::exception& error) {  // json's own (missing key, wrong type) and ours
    return std::unexpected(std::string(error.what()));
  }
}

bool ScriptedInJson(const std::string& text) {
  const json value = json::parse(text, nullptr, false);
  return value.is_object() && value.value("by", "") == "script";
}

std::string OutcomeToJson(const CommandOutcome& outcome) {
  json value = {{"succeeded", outcome.succeeded},
                {"reason", outcome.reason},
                {"object", outcome.object},
                {"t_start", outcome.t_start},
                {"t_end", outcome.t_end}};
  if (outcome.weight) value["weight"] = {{"value", outcome.weight->value}, {"spread", outcome.weight->spread}};
  return value.dump();
}

std::string RefusalToJson(const CommandRefusal& refusal) {
  return json{{"succeeded", false}, {"refused", refusal.code}, {"reason", refusal.message}}.dump();
}

std::expected<std::vector<ScheduledCommand>, std::string> ScheduleFromLog(const std::vector<CommandRow>& log) {
  std::vector<ScheduledCommand> schedule;
  for (const CommandRow& row : log) {
    const std::string where = "command " + std::to_string(row.seq) + " (tick " + std::to_string(row.tick) + ")";
    if (!schedule.empty() && row.tick < schedule.back().tick) return std::unexpected(where + ": out of tick order");
    auto command = CommandFromJson(row.command);
    if (!command) return std::unexpected(where + ": " + command.error());
    schedule.push_back({row.tick, std::move(*command), ScriptedInJson(row.command), RefusalInJson(row.outcome)});
  }
  return schedule;
}

}  // namespace simrip
