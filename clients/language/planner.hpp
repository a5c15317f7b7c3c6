// SimRip — from grounded actions to the robot's commands: "pick up the red ball and the blue
// one" becomes grasp, lift, put down, grasp, lift, because the gripper holds one thing; "put
// it behind the ball" becomes a put behind it, in the user's view once the robot has seen the
// user (the robot works the spot out, docs/PLACEMENT.md). Each step is a body for POST /v1/commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/memory.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

//! An action with its descriptions grounded to object ids.
struct GroundedAction {
  Action action;
  std::vector<std::string> objects;      //!< one or more (an "and" description: each in turn)
  std::string instrument;                //!< "touch X with Y": Y
  std::vector<std::string> destination;  //!< put's reference objects
};

struct PlanStep {
  nlohmann::json command;  //!< the body of POST /v1/commands
  std::string why;         //!< in English, for the answer
  //! A look that refreshes what the robot believes before it reaches: when it fails the plan
  //! goes on with the belief it had.
  bool optional = false;
};

//! What the planner knows of the table: the objects now, what the robot holds, and the
//! speaker's frame (for "give me").
struct PlanningScene {
  std::vector<ObjectRecord> objects;
  std::optional<std::string> held;
  std::optional<ViewFrame> speaker;
};

//! The steps, or why the actions cannot be carried out (e.g. "drop the ball" while holding
//! nothing) — the robot then does nothing at all.
std::expected<std::vector<PlanStep>, std::string> PlanSteps(const std::vector<GroundedAction>& actions,
                                                            const PlanningScene& scene);

//! The weighing steps that must come first: one per object whose weight a word needs.
std::vector<PlanStep> WeighingSteps(const std::vector<std::string>& ids, const std::optional<std::string>& held,
                                    const PlanningScene& scene);

}  // namespace simrip::language
