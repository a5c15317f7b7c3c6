// SimRip — question answering over the server's memory.
#include "clients/language/answers.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

#include "clients/language/phrases.hpp"
#include "clients/language/step_words.hpp"

namespace simrip::language {
namespace {

using nlohmann::json;

//! Within this of the speaker's line of sight an object is neither left nor right (the
//! server's dead band for relations).
constexpr double kDeadBand = 0.02;

json PointJson(const Point& p) { return json::array({p[0], p[1], p[2]}); }

const ObjectRecord* Find(const std::vector<ObjectRecord>& objects, const std::string& id) {
  for (const ObjectRecord& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

QuestionAnswer Say(std::string english, std::vector<std::string> referents = {}, json facts = json::object()) {
  QuestionAnswer answer;
  answer.english = std::move(english);
  answer.referents = std::move(referents);
  answer.facts = std::move(facts);
  return answer;
}

QuestionAnswer Failure(std::string why) {
  QuestionAnswer answer = Say(std::move(why));
  answer.status = QuestionAnswer::Status::kFailed;
  return answer;
}

QuestionAnswer NeedsWeights(std::vector<std::string> to_weigh) {
  QuestionAnswer answer;
  answer.status = QuestionAnswer::Status::kNeedsWeights;
  answer.to_weigh = std::move(to_weigh);
  return answer;
}

QuestionAnswer Ambiguous(std::vector<Candidate> candidates) {
  QuestionAnswer answer;
  answer.status = QuestionAnswer::Status::kAmbiguous;
  answer.candidates = std::move(candidates);
  return answer;
}

//! A grounding that is not a plain answer, as the question's answer; nullopt when resolved.
std::optional<QuestionAnswer> Unresolved(const Grounding& g) {
  switch (g.status) {
    case Grounding::Status::kResolved: return std::nullopt;
    case Grounding::Status::kNone: return Say(g.explanation);
    case Grounding::Status::kFailed: return Failure(g.explanation);
    case Grounding::Status::kNeedsWeights: return NeedsWeights(g.to_weigh);
    case Grounding::Status::kAmbiguous: return Ambiguous(g.candidates);
  }
  return std::nullopt;
}

std::vector<std::string> Ids(const std::vector<Candidate>& candidates) {
  std::vector<std::string> ids;
  for (const Candidate& c : candidates) ids.push_back(c.id);
  return ids;
}

//! What a grounding found: its referents when resolved, else its candidates.
const std::vector<Candidate>& Found(const Grounding& g) {
  return g.status == Grounding::Status::kResolved ? g.referents : g.candidates;
}

//! "I" or "you" past tense words for the time asked about.
bool IsPast(const TimeRef& time) { return time.kind != TimeRef::Kind::kNow && time.kind != TimeRef::Kind::kFuture; }

//! "is", "are", "was" or "were", for `count` things at the time asked about.
std::string Be(const TimeRef& time, std::size_t count) {
  return IsPast(time) ? (count == 1 ? "was" : "were") : (count == 1 ? "is" : "are");
}

std::vector<std::string> Names(const std::vector<ObjectRecord>& objects, const std::vector<std::string>& ids) {
  std::vector<std::string> names;
  for (const std::string& id : ids) {
    const ObjectRecord* o = Find(objects, id);
    names.push_back(o ? ObjectName(*o) : id);
  }
  return names;
}

std::string TimeWords(const TimeRef& time, double at) {
  switch (time.kind) {
    case TimeRef::Kind::kNow: return "";
    case TimeRef::Kind::kStart: return " at the start";
    case TimeRef::Kind::kAgo: return " " + Seconds(time.seconds) + " ago";
    default: return " at t=" + Seconds(at);
  }
}

//! The objects whose robot acts or user moves of `type` fall in [from, to].
std::vector<std::string> EventObjects(Memory& memory, const std::string& type, double from, double to, std::string& error) {
  std::vector<std::string> ids;
  auto events = memory.Events(type);
  if (!events) return error = events.error().message, ids;
  for (const EventRecord& e : *events) {
    if (e.t >= from && e.t <= to && std::find(ids.begin(), ids.end(), e.object) == ids.end()) ids.push_back(e.object);
  }
  return ids;
}

//! What "what did you touch" and its kin ask of the events, and how the answer says it.
struct ActWords {
  const char* event;
  const char* did;   //!< before the objects: "I touched "
  const char* none;  //!< when there are none
};

ActWords ActWordsFor(Question::Kind kind) {
  switch (kind) {
    case Question::Kind::kWhatMoved: return {"moved_by_user", "You moved ", "I did not see you move anything."};
    case Question::Kind::kWhatWeighed: return {"weighed", "I weighed ", "I have not weighed anything."};
    case Question::Kind::kWhatReleased: return {"released", "I put down ", "I have not put anything down."};
    default: return {"touched", "I touched ", "I have not touched anything."};
  }
}

//! "the red block (o3) at 0.20 kg and the blue ball (o5) at 0.05 kg": each with its latest reading.
std::string WeighedList(const std::vector<ObjectRecord>& objects, const std::vector<std::string>& ids) {
  std::vector<std::string> names = Names(objects, ids);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const ObjectRecord* o = Find(objects, ids[i]);
    if (o != nullptr && o->weight) names[i] += " at " + Kilograms(*o->weight);
  }
  return ListOf(names);
}

//! A question with what answering it may need: where to look, the time it asks about (`at`, said as
//! `when`) and the objects remembered then.
struct Asked {
  const Utterance& utterance;
  const Question& question;
  Grounder& grounder;
  Memory& memory;
  const ColourRegions& colours;
  const GroundingContext& context;
  double now;
  double at;
  std::string when;
  const std::vector<ObjectRecord>& objects;

  //! The question's subject, grounded at the time asked about.
  Grounding Subject() const { return grounder.Ground(utterance, question.subject, at, context); }
};

//! "what are you holding", "what have you held": the grasp at the time, or every one so far.
QuestionAnswer AnswerHolding(const Asked& a) {
  const TimeRef& time = a.question.time;
  if (time.kind == TimeRef::Kind::kPast) {
    std::string error;
    const auto held = EventObjects(a.memory, "grasped", 0.0, a.now, error);
    if (!error.empty()) return Failure(error);
    return Say(held.empty() ? "I have not held anything." : "I have held " + ListOf(Names(a.objects, held)) + ".", held);
  }
  auto held = a.memory.HeldAt(a.at);
  if (!held) return Failure(held.error().message);
  const std::string verb = IsPast(time) ? "was" : "am";
  if (!*held) return Say("I " + verb + " holding nothing" + a.when + ".", {}, {{"t", a.at}, {"holding", nullptr}});
  return Say("I " + verb + " holding " + ListOf(Names(a.objects, {**held})) + a.when + ".", {**held},
             {{"t", a.at}, {"holding", **held}});
}

//! "what did you touch" and its kin: the objects of the acts since the time asked about.
QuestionAnswer AnswerActs(const Asked& a) {
  const Question& q = a.question;
  const ActWords words = ActWordsFor(q.kind);
  const double from = q.time.kind == TimeRef::Kind::kPast ? 0.0 : a.at;
  std::string error;
  const auto ids = EventObjects(a.memory, words.event, from, a.now, error);
  if (!error.empty()) return Failure(error);
  auto latest = a.memory.ObjectsAt(a.now);
  if (!latest) return Failure(latest.error().message);
  if (ids.empty()) return Say(words.none);
  const std::string list = q.kind == Question::Kind::kWhatWeighed ? WeighedList(*latest, ids) : ListOf(Names(*latest, ids));
  return Say(words.did + list + ".", ids);
}

//! "how many balls are there": every object the subject fits, ambiguous or not.
QuestionAnswer AnswerHowMany(const Asked& a) {
  const Question& q = a.question;
  const Grounding g = a.Subject();
  if (g.status == Grounding::Status::kNone) {
    return Say("There " + Be(q.time, 0) + " none" + a.when + ": " + g.explanation, {}, {{"count", 0}});
  }
  if (auto other = Unresolved(g); other && g.status != Grounding::Status::kAmbiguous) return *other;
  const std::vector<std::string> ids = Ids(Found(g));
  const std::string noun = KindPhrase(a.utterance.descriptions[q.subject]);
  const std::string counted = std::to_string(ids.size()) + " " + noun + (ids.size() == 1 ? "" : "s");
  return Say("There " + Be(q.time, ids.size()) + " " + counted + a.when + ": " + ListOf(Names(a.objects, ids)) + ".", ids,
             {{"count", ids.size()}});
}

//! "is there a green ball": yes with every candidate, when any fits.
QuestionAnswer AnswerIsThere(const Asked& a) {
  const Grounding g = a.Subject();
  if (g.status == Grounding::Status::kNone) return Say("No. " + g.explanation, {}, {{"exists", false}});
  if (g.status == Grounding::Status::kResolved || g.status == Grounding::Status::kAmbiguous) {
    const std::vector<std::string> ids = Ids(g.candidates);
    return Say("Yes: " + ListOf(Names(a.objects, ids)) + ".", ids, {{"exists", true}});
  }
  return *Unresolved(g);
}

//! "is the blue ball on my left": yes when the test holds every referent of the subject. A
//! weight word asks of the subject's own readings (weighing it first when it never was):
//! weighing every object of its kind would be wasted.
QuestionAnswer AnswerIsIt(const Asked& a) {
  const Question& q = a.question;
  const Grounding subject = a.Subject();
  if (auto other = Unresolved(subject)) return *other;
  const std::vector<std::string> ids = Ids(subject.referents);
  auto latest = a.memory.ObjectsAt(a.now);
  if (!latest) return Failure(latest.error().message);
  Utterance unweighed = a.utterance;
  Description& test = unweighed.descriptions.at(static_cast<std::size_t>(q.test));
  std::set<std::string> wrong_weight;
  if (test.weight && !test.superlative) {
    const std::string wanted = *test.weight == Description::Weight::kHeavy ? "heavy" : "light";
    std::vector<std::string> to_weigh;
    for (const std::string& id : ids) {
      const ObjectRecord* o = Find(*latest, id);
      if (o == nullptr || !o->weight) to_weigh.push_back(id);
      else if (o->weight_category != wanted) wrong_weight.insert(id);
    }
    if (!to_weigh.empty()) return NeedsWeights(to_weigh);
    test.weight.reset();
  }
  const Grounding fit = a.grounder.Ground(unweighed, q.test, a.at, a.context);
  if (fit.status == Grounding::Status::kFailed || fit.status == Grounding::Status::kNeedsWeights) return *Unresolved(fit);
  if (fit.status == Grounding::Status::kAmbiguous) {
    const std::vector<std::string> tied = Ids(fit.candidates);
    return Say("I cannot tell: " + ListOf(Names(*latest, tied)) + " fit about equally.", tied);
  }
  std::vector<std::string> holding;
  for (const std::string& id : ids) {
    const auto in = [&](const Candidate& c) { return c.id == id; };
    const bool fits = fit.status == Grounding::Status::kResolved &&
                      std::any_of(fit.referents.begin(), fit.referents.end(), in);
    if (fits && !wrong_weight.contains(id)) holding.push_back(id);
  }
  const auto be = [&](std::size_t count) { return " " + Be(q.time, count) + " "; };
  const std::string asked = SwapPerson(Lowercase(q.predicate)) + TimeWords(q.time, a.at) + ".";
  const bool holds = holding.size() == ids.size();
  const json facts = {{"holds", holds}, {"holding", holding}};
  if (holds) return Say("Yes: " + ListOf(Names(*latest, ids)) + be(ids.size()) + asked, ids, facts);
  if (holding.empty()) return Say("No: " + ListOf(Names(*latest, ids)) + be(ids.size()) + "not " + asked, ids, facts);
  return Say("No: only " + ListOf(Names(*latest, holding)) + be(holding.size()) + asked, ids, facts);
}

//! "which ball is on my left": the subject narrowed by the predicate, said in the user's person.
QuestionAnswer AnswerWhich(const Asked& a) {
  const Question& q = a.question;
  const Grounding g = a.Subject();
  if (g.status == Grounding::Status::kNone) return Say("None. " + g.explanation, {}, {{"objects", json::array()}});
  const std::vector<std::string> ids = Ids(Found(g));
  if (g.status == Grounding::Status::kAmbiguous) {
    return Say("I cannot tell which: " + ListOf(Names(a.objects, ids)) + " fit about equally.", ids, {{"objects", ids}});
  }
  if (auto other = Unresolved(g)) return *other;
  const std::string english =
      ListOf(Names(a.objects, ids)) + " " + Be(q.time, ids.size()) + " " + SwapPerson(Lowercase(q.predicate)) + a.when + ".";
  return Say(Sentence(english), ids, {{"objects", ids}});
}

//! "what is on my left": whatever the subject's clause fits, ambiguous or not.
QuestionAnswer AnswerWhat(const Asked& a) {
  const Grounding g = a.Subject();
  const Description& subject = a.utterance.descriptions[static_cast<std::size_t>(a.question.subject)];
  const std::string where = Sentence(subject.spatial.empty() ? "I see" : ClausePhrase(a.utterance, subject.spatial.front()));
  if (g.status == Grounding::Status::kNone) return Say(where + a.when + ": nothing.", {}, {{"objects", json::array()}});
  if (auto other = Unresolved(g); other && g.status != Grounding::Status::kAmbiguous) return *other;
  const std::vector<std::string> ids = Ids(Found(g));
  return Say(where + a.when + ": " + ListOf(Names(a.objects, ids)) + ".", ids, {{"objects", ids}});
}

QuestionAnswer AnswerWhere(const Asked& a, const ObjectRecord& object) {
  const std::string was = Be(a.question.time, 1);
  std::string english = ObjectName(object) + " " + was + " at " + Metres(object.position) + a.when;
  const std::string place = PlacePhrase(object, a.memory, a.at);
  if (!place.empty()) english += ", " + place;
  if (object.status == "out_of_view") english += "; it " + was + " out of my view, so that is where I believe it to be";
  if (object.status == "occluded") english += "; it " + was + " hidden from my view, so that is where I believe it to be";
  english[0] = 'T';
  return Say(english + ".", {object.id}, {{"t", a.at}, {"position", PointJson(object.position)}, {"status", object.status}});
}

QuestionAnswer AnswerColour(const Asked& a, const ObjectRecord& object) {
  const std::string word = a.colours.BestWord(object.rgb);
  return Say("It " + Be(a.question.time, 1) + " " + word + ": " + ObjectName(object) + ".", {object.id},
             {{"colour", word}, {"rgb", object.rgb}});
}

QuestionAnswer AnswerShape(const Asked& a, const ObjectRecord& object) {
  return Say("It " + Be(a.question.time, 1) + " a " + object.shape + ": " + ObjectName(object) + ".", {object.id},
             {{"shape", object.shape}});
}

//! "how heavy is it": the latest reading, whatever the time asked about; a weighing when none.
QuestionAnswer AnswerHowHeavy(const Asked& a, const ObjectRecord& object) {
  auto latest = a.memory.ObjectsAt(a.now);
  if (!latest) return Failure(latest.error().message);
  const ObjectRecord* current = Find(*latest, object.id);
  if (current == nullptr || !current->weight) return NeedsWeights({object.id});
  return Say(ObjectName(object) + " weighs " + Kilograms(*current->weight) + ": " + current->weight_category + ".", {object.id},
             {{"weight", *current->weight}, {"category", current->weight_category}});
}

QuestionAnswer AnswerWhereWillBe(const Asked& a, const ObjectRecord& object) {
  const double horizon = a.question.time.seconds;
  auto predicted = a.memory.PredictedPosition(object.id, horizon);
  if (!predicted) return Failure(predicted.error().message);
  return Say("In " + Seconds(horizon) + " " + ObjectName(object) + " will be at " + Metres(*predicted) + " (it is at " +
                 Metres(object.position) + " now).",
             {object.id}, {{"position", PointJson(*predicted)}, {"horizon", horizon}});
}

//! A question about one object: `answer` once the subject is just one, else why it is not.
template <QuestionAnswer (*answer)(const Asked&, const ObjectRecord&)>
QuestionAnswer AboutOne(const Asked& a) {
  const Grounding g = a.Subject();
  if (auto other = Unresolved(g)) return *other;
  if (g.referents.size() != 1) return Ambiguous(g.referents);
  return answer(a, *Find(a.objects, g.referents.front().id));
}

struct KindAnswer {
  Question::Kind kind;
  QuestionAnswer (*answer)(const Asked&);
};

//! Each kind of question's answer: the robot's own acts need no subject; every other kind
//! grounds its subject first, and AboutOne's need it to be one object.
constexpr KindAnswer kAnswers[] = {
    {Question::Kind::kWhatHolding, AnswerHolding},
    {Question::Kind::kWhatMoved, AnswerActs},
    {Question::Kind::kWhatTouched, AnswerActs},
    {Question::Kind::kWhatWeighed, AnswerActs},
    {Question::Kind::kWhatReleased, AnswerActs},
    {Question::Kind::kHowMany, AnswerHowMany},
    {Question::Kind::kIsThere, AnswerIsThere},
    {Question::Kind::kIsIt, AnswerIsIt},
    {Question::Kind::kWhich, AnswerWhich},
    {Question::Kind::kWhat, AnswerWhat},
    {Question::Kind::kWhere, AboutOne<AnswerWhere>},
    {Question::Kind::kWhatColour, AboutOne<AnswerColour>},
    {Question::Kind::kWhatShape, AboutOne<AnswerShape>},
    {Question::Kind::kHowHeavy, AboutOne<AnswerHowHeavy>},
    {Question::Kind::kWhereWillBe, AboutOne<AnswerWhereWillBe>},
};

}  // namespace

std::string PlacePhrase(const ObjectRecord& object, Memory& memory, double t) {
  std::string phrase;
  if (auto frame = memory.UserFrame(t)) {
    const double lateral = frame->InView(object.position)[1];
    if (lateral > kDeadBand) phrase = "on your left";
    else if (lateral < -kDeadBand) phrase = "on your right";
    else phrase = "straight ahead of you";
  }
  if (auto objects = memory.PresentAt(t)) {
    const ObjectRecord* nearest = nullptr;
    double best = 1e9;
    for (const ObjectRecord& other : *objects) {
      const double d = std::hypot(other.position[0] - object.position[0], other.position[1] - object.position[1]);
      if (other.id != object.id && d < best) best = d, nearest = &other;
    }
    if (nearest != nullptr) phrase += (phrase.empty() ? "" : ", ") + std::string("nearest to ") + ObjectName(*nearest);
  }
  return phrase;
}

QuestionAnswer AnswerQuestion(const Utterance& utterance, Grounder& grounder, Memory& memory,
                              const ColourRegions& colours, const GroundingContext& context, double now) {
  const Question& q = *utterance.question;
  std::string why;
  const std::optional<double> resolved = grounder.Resolve(q.time, utterance, now, context, why);
  if (!resolved) return Say(why);
  const double at = q.kind == Question::Kind::kWhereWillBe ? now : *resolved;
  auto objects = memory.ObjectsAt(at);
  if (!objects) return Failure(objects.error().message);
  const auto answerer = std::ranges::find(kAnswers, q.kind, &KindAnswer::kind);
  if (answerer == std::end(kAnswers)) return Failure("I cannot answer that kind of question yet.");
  return answerer->answer({utterance, q, grounder, memory, colours, context, now, at, TimeWords(q.time, at), *objects});
}

}  // namespace simrip::language
