// SimRip — question answering over the server's memory.
#include "clients/language/answers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "clients/language/phrases.hpp"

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

//! A grounding that is not a plain answer, as the question's answer; nullopt when resolved.
std::optional<QuestionAnswer> Unresolved(const Grounding& g) {
  switch (g.status) {
    case Grounding::Status::kResolved: return std::nullopt;
    case Grounding::Status::kNone: return Say(g.explanation);
    case Grounding::Status::kFailed: return Failure(g.explanation);
    case Grounding::Status::kNeedsWeights: {
      QuestionAnswer answer;
      answer.status = QuestionAnswer::Status::kNeedsWeights;
      answer.to_weigh = g.to_weigh;
      return answer;
    }
    case Grounding::Status::kAmbiguous: {
      QuestionAnswer answer;
      answer.status = QuestionAnswer::Status::kAmbiguous;
      answer.candidates = g.candidates;
      return answer;
    }
  }
  return std::nullopt;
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

//! "is the blue ball on my left": yes when the test holds every referent of the subject. A
//! weight word asks of the subject's own readings (weighing it first when it never was):
//! weighing every object of its kind would be wasted.
QuestionAnswer AnswerIsIt(const Utterance& utterance, const Grounding& subject, Grounder& grounder, Memory& memory,
                          const GroundingContext& context, double at, double now) {
  const Question& q = *utterance.question;
  if (auto other = Unresolved(subject)) return *other;
  std::vector<std::string> ids;
  for (const Candidate& c : subject.referents) ids.push_back(c.id);
  auto latest = memory.ObjectsAt(now);
  if (!latest) return Failure(latest.error().message);
  Utterance unweighed = utterance;
  Description& test = unweighed.descriptions.at(static_cast<std::size_t>(q.test));
  std::set<std::string> wrong_weight;
  if (test.weight && !test.superlative) {
    const std::string wanted = *test.weight == Description::Weight::kHeavy ? "heavy" : "light";
    QuestionAnswer weigh;
    weigh.status = QuestionAnswer::Status::kNeedsWeights;
    for (const std::string& id : ids) {
      const ObjectRecord* o = Find(*latest, id);
      if (o == nullptr || !o->weight) weigh.to_weigh.push_back(id);
      else if (o->weight_category != wanted) wrong_weight.insert(id);
    }
    if (!weigh.to_weigh.empty()) return weigh;
    test.weight.reset();
  }
  const Grounding fit = grounder.Ground(unweighed, q.test, at, context);
  if (fit.status == Grounding::Status::kFailed || fit.status == Grounding::Status::kNeedsWeights) return *Unresolved(fit);
  if (fit.status == Grounding::Status::kAmbiguous) {
    std::vector<std::string> tied;
    for (const Candidate& c : fit.candidates) tied.push_back(c.id);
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
  const std::string asked = SwapPerson(Lowercase(q.predicate)) + TimeWords(q.time, at) + ".";
  const bool holds = holding.size() == ids.size();
  const json facts = {{"holds", holds}, {"holding", holding}};
  if (holds) return Say("Yes: " + ListOf(Names(*latest, ids)) + be(ids.size()) + asked, ids, facts);
  if (holding.empty()) return Say("No: " + ListOf(Names(*latest, ids)) + be(ids.size()) + "not " + asked, ids, facts);
  return Say("No: only " + ListOf(Names(*latest, holding)) + be(holding.size()) + asked, ids, facts);
}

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
  const std::string was = IsPast(q.time) ? "was" : "is";
  const std::string when = TimeWords(q.time, at);
  auto objects = memory.ObjectsAt(at);
  if (!objects) return Failure(objects.error().message);

  switch (q.kind) {
    case Question::Kind::kWhatHolding: {
      if (q.time.kind == TimeRef::Kind::kPast) {
        std::string error;
        const auto held = EventObjects(memory, "grasped", 0.0, now, error);
        if (!error.empty()) return Failure(error);
        return Say(held.empty() ? "I have not held anything." : "I have held " + ListOf(Names(*objects, held)) + ".", held);
      }
      auto held = memory.HeldAt(at);
      if (!held) return Failure(held.error().message);
      const std::string verb = IsPast(q.time) ? "was" : "am";
      if (!*held) return Say("I " + verb + " holding nothing" + when + ".", {}, {{"t", at}, {"holding", nullptr}});
      return Say("I " + verb + " holding " + ListOf(Names(*objects, {**held})) + when + ".", {**held},
                 {{"t", at}, {"holding", **held}});
    }
    case Question::Kind::kWhatMoved:
    case Question::Kind::kWhatTouched:
    case Question::Kind::kWhatWeighed:
    case Question::Kind::kWhatReleased: {
      const ActWords words = ActWordsFor(q.kind);
      const double from = q.time.kind == TimeRef::Kind::kPast ? 0.0 : at;
      std::string error;
      const auto ids = EventObjects(memory, words.event, from, now, error);
      if (!error.empty()) return Failure(error);
      auto latest = memory.ObjectsAt(now);
      if (!latest) return Failure(latest.error().message);
      if (ids.empty()) return Say(words.none);
      const std::string list = q.kind == Question::Kind::kWhatWeighed ? WeighedList(*latest, ids) : ListOf(Names(*latest, ids));
      return Say(words.did + list + ".", ids);
    }
    default: break;
  }

  Grounding g = grounder.Ground(utterance, q.subject, at, context);
  if (q.kind == Question::Kind::kHowMany) {
    if (g.status == Grounding::Status::kNone) return Say("There " + Be(q.time, 0) + " none" + when + ": " + g.explanation, {}, {{"count", 0}});
    if (auto other = Unresolved(g); other && g.status != Grounding::Status::kAmbiguous) return *other;
    const std::vector<Candidate>& found = g.status == Grounding::Status::kResolved ? g.referents : g.candidates;
    std::vector<std::string> ids;
    for (const Candidate& c : found) ids.push_back(c.id);
    const std::string noun = KindPhrase(utterance.descriptions[q.subject]);
    return Say("There " + Be(q.time, ids.size()) + " " +
                   std::to_string(ids.size()) + " " + noun + (ids.size() == 1 ? "" : "s") + when + ": " + ListOf(Names(*objects, ids)) + ".",
               ids, {{"count", ids.size()}});
  }
  if (q.kind == Question::Kind::kIsThere) {
    if (g.status == Grounding::Status::kNone) return Say("No. " + g.explanation, {}, {{"exists", false}});
    if (g.status == Grounding::Status::kResolved || g.status == Grounding::Status::kAmbiguous) {
      std::vector<std::string> ids;
      for (const Candidate& c : g.candidates) ids.push_back(c.id);
      return Say("Yes: " + ListOf(Names(*objects, ids)) + ".", ids, {{"exists", true}});
    }
    return *Unresolved(g);
  }
  if (q.kind == Question::Kind::kIsIt) return AnswerIsIt(utterance, g, grounder, memory, context, at, now);
  if (q.kind == Question::Kind::kWhich) {
    if (g.status == Grounding::Status::kNone) return Say("None. " + g.explanation, {}, {{"objects", json::array()}});
    std::vector<std::string> ids;
    for (const Candidate& c : g.status == Grounding::Status::kResolved ? g.referents : g.candidates) ids.push_back(c.id);
    if (g.status == Grounding::Status::kAmbiguous) {
      return Say("I cannot tell which: " + ListOf(Names(*objects, ids)) + " fit about equally.", ids, {{"objects", ids}});
    }
    if (auto other = Unresolved(g)) return *other;
    std::string english =
        ListOf(Names(*objects, ids)) + " " + Be(q.time, ids.size()) + " " + SwapPerson(Lowercase(q.predicate)) + when + ".";
    english[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(english[0])));
    return Say(english, ids, {{"objects", ids}});
  }
  if (q.kind == Question::Kind::kWhat) {
    const Description& subject = utterance.descriptions[static_cast<std::size_t>(q.subject)];
    std::string where = subject.spatial.empty() ? "I see" : ClausePhrase(utterance, subject.spatial.front());
    where[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(where[0])));
    if (g.status == Grounding::Status::kNone) return Say(where + when + ": nothing.", {}, {{"objects", json::array()}});
    if (auto other = Unresolved(g); other && g.status != Grounding::Status::kAmbiguous) return *other;
    std::vector<std::string> ids;
    for (const Candidate& c : g.status == Grounding::Status::kResolved ? g.referents : g.candidates) ids.push_back(c.id);
    return Say(where + when + ": " + ListOf(Names(*objects, ids)) + ".", ids, {{"objects", ids}});
  }
  if (auto other = Unresolved(g)) return *other;
  if (g.referents.size() != 1) {
    QuestionAnswer answer;
    answer.status = QuestionAnswer::Status::kAmbiguous;
    answer.candidates = g.referents;
    return answer;
  }
  const ObjectRecord& object = *Find(*objects, g.referents.front().id);
  const std::string name = ObjectName(object);
  switch (q.kind) {
    case Question::Kind::kWhere: {
      std::string english = name + " " + was + " at " + Metres(object.position) + when;
      const std::string place = PlacePhrase(object, memory, at);
      if (!place.empty()) english += ", " + place;
      if (object.status == "out_of_view") english += "; it " + was + " out of my view, so that is where I believe it to be";
      if (object.status == "occluded") english += "; it " + was + " hidden from my view, so that is where I believe it to be";
      english[0] = 'T';
      return Say(english + ".", {object.id}, {{"t", at}, {"position", PointJson(object.position)}, {"status", object.status}});
    }
    case Question::Kind::kWhatColour: {
      const std::string word = colours.BestWord(object.rgb);
      return Say("It " + was + " " + word + ": " + name + ".", {object.id},
                 {{"colour", word}, {"rgb", object.rgb}});
    }
    case Question::Kind::kWhatShape:
      return Say("It " + was + " a " + object.shape + ": " + name + ".", {object.id}, {{"shape", object.shape}});
    case Question::Kind::kHowHeavy: {
      auto latest = memory.ObjectsAt(now);
      if (!latest) return Failure(latest.error().message);
      const ObjectRecord* current = Find(*latest, object.id);
      if (current == nullptr || !current->weight) {
        QuestionAnswer answer;
        answer.status = QuestionAnswer::Status::kNeedsWeights;
        answer.to_weigh = {object.id};
        return answer;
      }
      return Say(name + " weighs " + Kilograms(*current->weight) + ": " + current->weight_category + ".", {object.id},
                 {{"weight", *current->weight}, {"category", current->weight_category}});
    }
    case Question::Kind::kWhereWillBe: {
      auto predicted = memory.PredictedPosition(object.id, q.time.seconds);
      if (!predicted) return Failure(predicted.error().message);
      return Say("In " + Seconds(q.time.seconds) + " " + name + " will be at " + Metres(*predicted) + " (it is at " +
                     Metres(object.position) + " now).",
                 {object.id}, {{"position", PointJson(*predicted)}, {"horizon", q.time.seconds}});
    }
    default: break;
  }
  return Failure("I cannot answer that kind of question yet.");
}

}  // namespace simrip::language
