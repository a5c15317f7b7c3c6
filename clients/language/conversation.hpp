// SimRip — one conversation with the robot: parse what the person said, ground it in the
// server's memory, weigh what must be weighed, ask when the words fit several objects equally,
// refuse honestly when they fit none, act, and answer in English and as JSON. It remembers
// what "it" was and the question it asked, so the next utterance can answer it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/api_client.hpp"
#include "clients/language/colour_regions.hpp"
#include "clients/language/grounder.hpp"
#include "clients/language/memory.hpp"
#include "clients/language/planner.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

struct Reply {
  enum class Status {
    kDone,           //!< the robot did what was asked
    kAnswered,       //!< a question, answered
    kClarify,        //!< the robot asks which object was meant; nothing was done
    kNothingDone,    //!< a false presupposition or an impossible request, said honestly
    kNotUnderstood,  //!< the words did not parse
    kFailed,         //!< the server refused or the robot's procedure failed
    kPlanned,        //!< planned only (acting off): the plan, or the weighing it starts with
  };
  Status status = Status::kNotUnderstood;
  std::string english;
  //! utterance, status, answer, parse, referents (ids and scores per description), plan
  //! (the commands), done (each command's outcome), and candidates when asking.
  nlohmann::json json;
};

std::string_view StatusName(Reply::Status status);

class Conversation {
 public:
  //! With `act` false the robot only plans: no command is sent, not even a weighing.
  explicit Conversation(ApiClient& api, bool act = true);

  Reply Say(const std::string& text);

 private:
  Reply Handle(const Utterance& utterance, GroundingContext context);
  Reply Ask(const Utterance& utterance, GroundingContext& context, double now);
  Reply Command(const Utterance& utterance, GroundingContext& context, double now);
  //! What grounding a command's words found in one round: the objects to weigh before it can
  //! go on, and each description's referents for the reply.
  struct CommandGrounding {
    std::vector<std::string> to_weigh;
    nlohmann::json referents = nlohmann::json::array();
  };
  //! Tests the command's condition, binding what it found; the reply to stop with when it
  //! does not hold or cannot be tested.
  std::optional<Reply> GroundCondition(const Utterance& utterance, GroundingContext& context, double now,
                                       CommandGrounding& found);
  //! Grounds the description `index` into `ids`; the reply to stop with when it is unclear,
  //! fits nothing or fails.
  std::optional<Reply> GroundReference(const Utterance& utterance, int index, const GroundingContext& context, double now,
                                       CommandGrounding& found, std::vector<std::string>& ids);
  std::expected<std::vector<GroundedAction>, Reply> GroundActions(const Utterance& utterance,
                                                                  const GroundingContext& context, double now,
                                                                  CommandGrounding& found);
  //! Plans the grounded actions and, when acting, carries them out.
  Reply Act(const Utterance& utterance, const std::vector<GroundedAction>& grounded, const nlohmann::json& referents,
            nlohmann::json& done, double now);
  //! Weighs `ids` and moves `now` past the weighing; the reply to stop with instead: `planned`
  //! with the weighing plan when only planning or after kMaxWeighingRounds, or the failure.
  std::optional<Reply> WeighFirst(const std::vector<std::string>& ids, int round, Reply planned, nlohmann::json& done,
                                  double& now);
  //! The steps that weigh `ids` from the robot's state at `now`.
  std::expected<std::vector<PlanStep>, Reply> WeighingPlan(const std::vector<std::string>& ids, double now);
  //! Weighs `ids`; false with the reply set on failure.
  bool Weigh(const std::vector<std::string>& ids, nlohmann::json& done, Reply& failure);
  std::optional<Reply> ResolvePending(const std::string& text);
  Reply Clarify(const Utterance& utterance, int description, const std::vector<Candidate>& candidates, double now);
  void LearnColours(double now);
  Reply Finish(Reply reply, const Utterance& utterance);

  ApiClient& api_;
  bool act_;
  Memory memory_;
  ColourRegions colours_;
  Grounder grounder_;
  std::vector<std::string> it_;  //!< what the last utterance was about
  struct Pending {
    Utterance utterance;
    GroundingContext context;
    int description = -1;
    std::vector<Candidate> candidates;
    std::vector<std::string> options;  //!< the phrase the question gave each candidate
  };
  std::optional<Pending> pending_;  //!< the question the robot asked
};

}  // namespace simrip::language
