// SimRip — the conversation loop: parse, ground (weighing first when a word needs it), plan,
// act, answer; clarifying questions and honest refusals instead of guesses.
#include "clients/language/conversation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "clients/language/answers.hpp"
#include "clients/language/clarify.hpp"
#include "clients/language/executor.hpp"
#include "clients/language/parser.hpp"
#include "clients/language/phrases.hpp"
#include "clients/language/planner.hpp"
#include "clients/language/step_words.hpp"
#include "clients/language/utterance_json.hpp"

namespace simrip::language {
namespace {

using nlohmann::json;

//! Weighing changes what is known, never what the words say: two rounds always settle it.
constexpr int kMaxWeighingRounds = 2;

Reply Make(Reply::Status status, std::string english, json extra = json::object()) {
  Reply reply{status, std::move(english), std::move(extra)};
  return reply;
}

json CandidatesJson(const std::vector<Candidate>& candidates) {
  json list = json::array();
  for (const Candidate& c : candidates) list.push_back({{"id", c.id}, {"score", c.score}});
  return list;
}

//! "All right, I will not touch the red ball.": what the utterance declined, in the robot's
//! words; "" when it declined nothing.
std::string DeclinedWords(const Utterance& utterance) {
  if (utterance.declined.empty()) return "";
  std::vector<std::string> phrases;
  for (const std::string& said : utterance.declined) phrases.push_back(SwapPerson(Lowercase(said)));
  return "All right, I will not " + ListOf(phrases) + ".";
}

//! `english` after what the utterance declined, if anything.
std::string AfterDeclined(const Utterance& utterance, const std::string& english) {
  const std::string declined = DeclinedWords(utterance);
  return declined.empty() ? english : declined + " " + english;
}

//! "I could not <why the step was planned>: <why it failed>."
std::string CouldNot(const StepResult& failed) { return "I could not " + failed.step.why + ": " + failed.reason + "."; }

//! What the robot did, in its words: the weighings already in `done`, then each step that
//! succeeded (appending every result to `done`), and what failed if `all` did not succeed.
std::string DoneWords(const Utterance& utterance, const std::vector<StepResult>& results, bool all,
                      const std::vector<ObjectRecord>& objects, json& done) {
  std::vector<std::string> words;
  for (const json& d : done) {
    const PlanStep weighing{d["command"], "", false};
    if (std::string w = StepWords(weighing, d["outcome"], objects, true); d["command"]["action"] == "weigh" && !w.empty()) {
      words.push_back(w);
    }
  }
  for (const StepResult& r : results) {
    done.push_back({{"command", r.step.command}, {"outcome", r.outcome}});
    if (r.succeeded) {
      if (std::string w = StepWords(r.step, r.outcome, objects, true); !w.empty()) words.push_back(w);
    }
  }
  std::string english = words.empty() ? "There was nothing to do." : Sentence(ListOf(words)) + ".";
  if (utterance.corrected) english = "All right, not that one. " + english;
  english = AfterDeclined(utterance, english);
  if (!all) english.append(" ").append(CouldNot(results.back()));
  return english;
}

}  // namespace

std::string_view StatusName(Reply::Status status) {
  switch (status) {
    case Reply::Status::kDone: return "done";
    case Reply::Status::kAnswered: return "answered";
    case Reply::Status::kClarify: return "clarify";
    case Reply::Status::kNothingDone: return "nothing_done";
    case Reply::Status::kNotUnderstood: return "not_understood";
    case Reply::Status::kFailed: return "failed";
    case Reply::Status::kPlanned: return "planned";
  }
  return "failed";
}

Conversation::Conversation(ApiClient& api, bool act) : api_(api), act_(act), memory_(api), grounder_(memory_, colours_) {}

Reply Conversation::Say(const std::string& text) {
  memory_.Refresh();
  if (pending_) {
    if (std::optional<Reply> answered = ResolvePending(text)) return *answered;
  }
  auto parsed = Parse(text);
  if (!parsed) {
    return Make(Reply::Status::kNotUnderstood, parsed.error().message, {{"utterance", text}, {"status", "not_understood"}, {"answer", parsed.error().message}});
  }
  GroundingContext context;
  context.it = it_;
  return Handle(*parsed, context);
}

Reply Conversation::Handle(const Utterance& utterance, GroundingContext context) {
  auto now = memory_.Now();
  if (!now) return Finish(Make(Reply::Status::kFailed, now.error().message), utterance);
  LearnColours(*now);
  return utterance.question ? Ask(utterance, context, *now) : Command(utterance, context, *now);
}

void Conversation::LearnColours(double now) {
  colours_ = ColourRegions();
  std::vector<double> times{now};
  if (auto start = memory_.Start()) times.push_back(*start);
  for (double t : times) {
    if (auto objects = memory_.ObjectsAt(t)) {
      for (const ObjectRecord& o : *objects) colours_.Learn(o.colour_name, o.rgb);
    }
  }
}

std::expected<std::vector<PlanStep>, Reply> Conversation::WeighingPlan(const std::vector<std::string>& ids, double now) {
  auto held = memory_.HeldAt(now);
  auto objects = memory_.PresentAt(now);
  if (!held || !objects) return std::unexpected(Make(Reply::Status::kFailed, (!held ? held.error() : objects.error()).message));
  return WeighingSteps(ids, *held, PlanningScene{*objects, *held, std::nullopt});
}

bool Conversation::Weigh(const std::vector<std::string>& ids, json& done, Reply& failure) {
  auto steps = WeighingPlan(ids, *memory_.Now());
  if (!steps) {
    failure = steps.error();
    return false;
  }
  const std::vector<StepResult> results = Execute(api_, *steps);
  for (const StepResult& r : results) done.push_back({{"command", r.step.command}, {"outcome", r.outcome}});
  if (!AllSucceeded(results, steps->size())) {
    failure = Make(Reply::Status::kFailed, CouldNot(results.back()));
    return false;
  }
  memory_.Refresh();  // the weights are in the model now, and time has moved on
  return true;
}

Reply Conversation::Ask(const Utterance& utterance, GroundingContext& context, double now) {
  json done = json::array();
  for (int round = 0;; ++round) {
    QuestionAnswer answer = AnswerQuestion(utterance, grounder_, memory_, colours_, context, now);
    switch (answer.status) {
      case QuestionAnswer::Status::kAnswered:
        it_ = answer.referents.empty() ? it_ : answer.referents;
        return Finish(Make(Reply::Status::kAnswered, answer.english,
                           {{"facts", answer.facts}, {"referents", answer.referents}, {"done", done}}),
                      utterance);
      case QuestionAnswer::Status::kFailed: return Finish(Make(Reply::Status::kFailed, answer.english), utterance);
      case QuestionAnswer::Status::kAmbiguous:
        return Clarify(utterance, utterance.question->subject, answer.candidates, now);
      case QuestionAnswer::Status::kNeedsWeights: break;
    }
    Reply planned = Make(Reply::Status::kPlanned, "I would have to weigh " + ListOf(answer.to_weigh) + " first.");
    if (std::optional<Reply> stop = WeighFirst(answer.to_weigh, round, std::move(planned), done, now)) return Finish(*stop, utterance);
  }
}

std::optional<Reply> Conversation::WeighFirst(const std::vector<std::string>& ids, int round, Reply planned, json& done,
                                              double& now) {
  if (!act_ || round >= kMaxWeighingRounds) {
    auto plan = WeighingPlan(ids, now);
    if (!plan) return plan.error();
    planned.json["plan"] = PlanJson(*plan);
    return planned;
  }
  Reply failure;
  if (!Weigh(ids, done, failure)) return failure;
  auto later = memory_.Now();
  if (!later) return Make(Reply::Status::kFailed, later.error().message);
  now = *later;
  return std::nullopt;
}

Reply Conversation::Command(const Utterance& utterance, GroundingContext& context, double now) {
  if (utterance.actions.empty()) return Finish(Make(Reply::Status::kNothingDone, DeclinedWords(utterance)), utterance);
  json done = json::array();
  for (int round = 0;; ++round) {
    CommandGrounding found;
    if (std::optional<Reply> stop = GroundCondition(utterance, context, now, found)) return Finish(*stop, utterance);
    auto grounded = GroundActions(utterance, context, now, found);
    if (!grounded) return Finish(grounded.error(), utterance);
    if (found.to_weigh.empty()) return Finish(Act(utterance, *grounded, found.referents, done, now), utterance);
    Reply planned = Make(Reply::Status::kPlanned, "First I must weigh " + ListOf(found.to_weigh) + "; what I do next depends on it.",
                         {{"then", "re-ground after weighing"}});
    if (std::optional<Reply> stop = WeighFirst(found.to_weigh, round, std::move(planned), done, now)) return Finish(*stop, utterance);
  }
}

std::optional<Reply> Conversation::GroundCondition(const Utterance& utterance, GroundingContext& context, double now,
                                                   CommandGrounding& found) {
  if (!utterance.condition) return std::nullopt;
  const Condition& condition = *utterance.condition;
  Grounding g = grounder_.Ground(utterance, condition.description, now, context);
  if (g.status == Grounding::Status::kFailed) return Make(Reply::Status::kFailed, g.explanation);
  if (g.status == Grounding::Status::kNeedsWeights) {
    found.to_weigh = g.to_weigh;
    return std::nullopt;
  }
  const bool exists = g.status == Grounding::Status::kResolved || g.status == Grounding::Status::kAmbiguous;
  const std::string kind = KindPhrase(utterance.descriptions[condition.description]);
  if (exists == condition.negated) {
    const std::string why = exists ? "There is a " + kind + ", so I did nothing." : g.explanation + " So I did nothing.";
    return Make(Reply::Status::kNothingDone, why, {{"condition", exists}});
  }
  if (exists) {  // "them" after "if there are two balls" is both; an unclear one, the best
    std::vector<std::string>& bound = context.bound[condition.description];
    if (g.status == Grounding::Status::kResolved) {
      for (const Candidate& c : g.referents) bound.push_back(c.id);
    } else {
      bound = {g.candidates.front().id};
    }
  }
  return std::nullopt;
}

std::optional<Reply> Conversation::GroundReference(const Utterance& utterance, int index, const GroundingContext& context,
                                                   double now, CommandGrounding& found, std::vector<std::string>& ids) {
  Grounding g = grounder_.Ground(utterance, index, now, context);
  switch (g.status) {
    case Grounding::Status::kResolved:
      for (const Candidate& c : g.referents) ids.push_back(c.id);
      found.referents.push_back({{"description", utterance.descriptions[index].text},
                                 {"ids", ids},
                                 {"candidates", CandidatesJson(g.candidates)}});
      return std::nullopt;
    case Grounding::Status::kNeedsWeights:
      for (const std::string& id : g.to_weigh) {
        if (std::find(found.to_weigh.begin(), found.to_weigh.end(), id) == found.to_weigh.end()) found.to_weigh.push_back(id);
      }
      return std::nullopt;
    case Grounding::Status::kAmbiguous: return Clarify(utterance, index, g.candidates, now);
    case Grounding::Status::kNone: return Make(Reply::Status::kNothingDone, g.explanation + " So I did nothing.");
    case Grounding::Status::kFailed: return Make(Reply::Status::kFailed, g.explanation);
  }
  std::unreachable();
}

std::expected<std::vector<GroundedAction>, Reply> Conversation::GroundActions(const Utterance& utterance,
                                                                            const GroundingContext& context, double now,
                                                                            CommandGrounding& found) {
  std::vector<GroundedAction> grounded;
  for (const Action& action : utterance.actions) {
    GroundedAction a{action, {}, {}, {}};
    if (action.object >= 0) {
      if (auto stop = GroundReference(utterance, action.object, context, now, found, a.objects)) return std::unexpected(*stop);
    }
    if (action.instrument >= 0) {
      std::vector<std::string> ids;
      if (auto stop = GroundReference(utterance, action.instrument, context, now, found, ids)) return std::unexpected(*stop);
      if (!ids.empty()) a.instrument = ids.front();
    }
    for (int destination : action.destination) {
      std::vector<std::string> ids;
      if (auto stop = GroundReference(utterance, destination, context, now, found, ids)) return std::unexpected(*stop);
      if (!ids.empty()) a.destination.push_back(ids.front());
    }
    grounded.push_back(std::move(a));
  }
  return grounded;
}

Reply Conversation::Act(const Utterance& utterance, const std::vector<GroundedAction>& grounded, const json& referents,
                        json& done, double now) {
  auto objects = memory_.PresentAt(now);
  auto held = memory_.HeldAt(now);
  if (!objects || !held) return Make(Reply::Status::kFailed, (!objects ? objects.error() : held.error()).message);
  PlanningScene scene{*objects, *held, std::nullopt};
  if (auto frame = memory_.UserFrame(now)) scene.speaker = *frame;
  auto steps = PlanSteps(grounded, scene);
  if (!steps) return Make(Reply::Status::kNothingDone, steps.error() + " So I did nothing.");
  const json plan = PlanJson(*steps);
  if (!grounded.empty() && !grounded.back().objects.empty()) it_ = grounded.back().objects;
  if (!act_) {
    return Make(Reply::Status::kPlanned, AfterDeclined(utterance, PlanSentence(*steps, *objects)), {{"plan", plan}, {"referents", referents}});
  }
  const std::vector<StepResult> results = Execute(api_, *steps);
  const bool all = AllSucceeded(results, steps->size());
  const std::string english = DoneWords(utterance, results, all, *objects, done);
  return Make(all ? Reply::Status::kDone : Reply::Status::kFailed, english,
              {{"plan", plan}, {"referents", referents}, {"done", done}});
}

Reply Conversation::Clarify(const Utterance& utterance, int description, const std::vector<Candidate>& candidates, double now) {
  std::vector<std::string> ids;
  for (const Candidate& c : candidates) ids.push_back(c.id);
  const std::vector<std::string> phrases = DistinguishingPhrases(ids, memory_, now);
  const std::string kind = KindPhrase(utterance.descriptions[description]);
  std::string options = phrases.front();
  for (std::size_t i = 1; i < phrases.size(); ++i) options += (i + 1 == phrases.size() ? " or " : ", ") + phrases[i];
  const std::string question = "Which " + kind + " do you mean: " + options + "?";
  GroundingContext context;
  context.it = it_;
  pending_ = Pending{utterance, context, description, candidates, phrases};
  return Finish(Make(Reply::Status::kClarify, question, {{"candidates", CandidatesJson(candidates)}, {"options", phrases}}),
                utterance);
}

std::optional<Reply> Conversation::ResolvePending(const std::string& text) {
  Pending pending = std::move(*pending_);
  pending_.reset();
  auto whole = Parse(text);
  if (whole && (whole->question || !whole->actions.empty())) return std::nullopt;  // a new request
  // The answer names one of the candidates: an id, the question's own words for one ("the one
  // on my left" for "the one on your left"), or a description in an object's place.
  std::vector<std::string> ids;
  for (const Candidate& c : pending.candidates) ids.push_back(c.id);
  std::string choice = NamedId(text, ids);
  const std::string said = SwapPerson(Lowercase(text));
  for (std::size_t i = 0; choice.empty() && i < pending.options.size(); ++i) {
    const std::string option = pending.options[i].substr(0, pending.options[i].rfind(" ("));
    if (option != ids[i] && said.find(option) != std::string::npos) choice = ids[i];
  }
  if (choice.empty()) {
    auto as_object = Parse("touch " + text);
    if (!as_object || as_object->actions.empty() || as_object->actions.front().object < 0) return std::nullopt;
    auto now = memory_.Now();
    if (!now) return Make(Reply::Status::kFailed, now.error().message);
    LearnColours(*now);
    Grounding g = grounder_.Ground(*as_object, as_object->actions.front().object, *now, pending.context);
    std::vector<Candidate> fits;
    for (const Candidate& c : g.candidates) {
      if (std::find(ids.begin(), ids.end(), c.id) != ids.end()) fits.push_back(c);
    }
    if (fits.empty() || (fits.size() > 1 && fits[0].score < 1.5 * fits[1].score)) {
      pending_ = pending;  // still not clear: the question stands
      std::string options = ids.front();
      for (std::size_t i = 1; i < ids.size(); ++i) options += (i + 1 == ids.size() ? " or " : ", ") + ids[i];
      const std::string english = "I still cannot tell which one you mean; say its id: " + options + ".";
      return Make(Reply::Status::kClarify, english,
                  {{"utterance", text}, {"status", "clarify"}, {"answer", english},
                   {"candidates", CandidatesJson(pending.candidates)}, {"options", pending.options}});
    }
    choice = fits.front().id;
  }
  pending.context.bound[pending.description] = {choice};
  return Handle(pending.utterance, pending.context);
}

Reply Conversation::Finish(Reply reply, const Utterance& utterance) {
  reply.json["utterance"] = utterance.text;
  reply.json["status"] = StatusName(reply.status);
  reply.json["answer"] = reply.english;
  reply.json["parse"] = ToJson(utterance);
  return reply;
}

}  // namespace simrip::language
