// SimRip — the robot's command log: each command it took up, as the episode's `commands` table
// keeps it (JSON, its objects resolved to where the model held them), and the log read back
// as a schedule, so a replay starts every command at the very tick it first took effect in.
#pragma once

#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "ports/command_sink.hpp"
#include "schema/episode_rows.hpp"

namespace simrip {

//! A logged command due at `tick`, for a replay.
struct ScheduledCommand {
  Tick tick = 0;
  RobotCommand command;
  bool scripted = false;  //!< the scene's own robot action, not a client's
  //! How the robot refused it where it was taken up, if it did: a replay refuses it the same
  //! way, whatever the robot's state (the scene's script may have been what stood in its way).
  std::optional<CommandRefusal> refusal;
  bool operator==(const ScheduledCommand&) const = default;
};

//! The command as the log's JSON text, with "by": "script" for the scene's own robot action;
//! CommandFromJson reads it back exactly.
std::string CommandToJson(const RobotCommand& command, bool scripted = false);
std::expected<RobotCommand, std::string> CommandFromJson(const std::string& text);
//! Whether the log's JSON text is of the scene's own robot action.
bool ScriptedInJson(const std::string& text);

//! A log row's outcome: how the command ended, or why the robot refused it.
std::string OutcomeToJson(const CommandOutcome& outcome);
std::string RefusalToJson(const CommandRefusal& refusal);

//! The log as a schedule in the order taken up; an error names the first row that is damaged
//! (unreadable JSON, ticks out of order).
std::expected<std::vector<ScheduledCommand>, std::string> ScheduleFromLog(const std::vector<CommandRow>& log);

}  // namespace simrip
