// SimRip — grounding descriptions: filters in the order that makes each cheap and honest
// (shape and colour, what happened, exceptions, where, size, then weight, which may need the
// robot to weigh), and a definite description's choice among what is left.
#include "clients/language/grounder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "clients/language/phrases.hpp"

namespace simrip::language {
namespace {

//! A colour word must fit at least this well; below it the object is another colour.
constexpr double kMinColourFit = 0.3;
//! A definite description takes its best candidate only when it fits this many times better
//! than the next; closer than that, the speaker has to say which.
constexpr double kClearlyBetter = 1.5;
//! A relation's score at and above which an object fits it fully: the server grades how far
//! past the dead band an object lies, but two objects both clearly on the left fit "on my
//! left" alike, and a definite description must then ask which.
constexpr double kFullFit = 0.25;
//! Sizes within this ratio are the same to a superlative: vision measures sizes to about a
//! tenth, so volumes to about a quarter.
constexpr double kSameRatio = 1.25;
//! Weights within this ratio are the same: weighing reads to about 5%.
constexpr double kSameWeightRatio = 1.1;
//! "that was on my left" looks back at most this many moments between the start and now.
constexpr int kMaxPastSamples = 16;
//! s between those moments at least; a long episode spreads the 16 wider, so a state that
//! held for less than the spacing may be missed.
constexpr double kPastSampleSpacing = 0.5;

std::string RelationName(Relation relation) {
  switch (relation) {
    case Relation::kLeftOf: return "left_of";
    case Relation::kRightOf: return "right_of";
    case Relation::kInFrontOf: return "in_front_of";
    case Relation::kBehind: return "behind";
    case Relation::kNear: return "near";
    case Relation::kFar: return "far";
    case Relation::kClosestTo: return "closest_to";
    case Relation::kBetween: return "between";
  }
  return "near";
}


//! The API's name of the event a TimeRef's act names.
std::string EventType(const std::string& act) { return act == "user_moved" ? "moved_by_user" : act; }

bool ShapeFits(Description::Shape shape, const std::string& reported) {
  switch (shape) {
    case Description::Shape::kAny: return true;
    case Description::Shape::kBall: return reported == "ball";
    case Description::Shape::kBlock: return reported == "block";
  }
  return true;
}

//! A failure that is the server's, not the words'.
Grounding Failed(const ApiError& error) {
  Grounding g;
  g.status = Grounding::Status::kFailed;
  g.explanation = error.message;
  return g;
}

Grounding None(std::string explanation) {
  Grounding g;
  g.status = Grounding::Status::kNone;
  g.explanation = std::move(explanation);
  return g;
}

Grounding Resolved(std::vector<Candidate> referents, std::vector<Candidate> candidates) {
  Grounding g;
  g.status = Grounding::Status::kResolved;
  g.referents = std::move(referents);
  g.candidates = std::move(candidates);
  return g;
}

Grounding NeedsWeights(std::vector<std::string> to_weigh, std::vector<Candidate> candidates) {
  Grounding g;
  g.status = Grounding::Status::kNeedsWeights;
  g.to_weigh = std::move(to_weigh);
  g.candidates = std::move(candidates);
  return g;
}

//! Errors that mean "the model did not know yet at that time", which a look back skips.
bool NotKnownThen(const ApiError& error) {
  return error.status == 404 || error.status == 416;
}

const ObjectRecord* Find(const std::vector<ObjectRecord>& objects, const std::string& id) {
  for (const ObjectRecord& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

double PlanarDistance(const Point& a, const Point& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

//! "two balls": the best two; "the two blue blocks": the two, when just so many fit or the two
//! fit clearly better than the rest. Fewer than asked for is a false presupposition.
Grounding Counted(const Description& d, const std::vector<Candidate>& ranked) {
  const std::size_t n = static_cast<std::size_t>(*d.count);
  const std::string kinds = KindPhrase(d) + "s";
  if (ranked.size() < n) {
    return None(ranked.size() == 1 ? "I know of only one " + KindPhrase(d) + "."
                                   : "I know of only " + std::to_string(ranked.size()) + " " + kinds + ".");
  }
  const std::vector<Candidate> best(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(n));
  const bool definite = d.determiner == Description::Determiner::kThe;
  if (definite && ranked.size() > n && ranked[n - 1].score < kClearlyBetter * ranked[n].score) {
    return None("I know of " + std::to_string(ranked.size()) + " " + kinds + ", not " + std::to_string(n) +
                ": tell me which.");
  }
  return Resolved(best, ranked);
}

//! "all the balls": every one; "a ball": the best; "the ball": the best only when it fits
//! clearly better than the next, else those about as good, for the speaker to choose among.
Grounding Chosen(Description::Determiner determiner, const std::vector<Candidate>& ranked) {
  switch (determiner) {
    case Description::Determiner::kAll: return Resolved(ranked, ranked);
    case Description::Determiner::kA: return Resolved({ranked.front()}, ranked);
    default: break;
  }
  if (ranked.size() == 1 || ranked[0].score >= kClearlyBetter * ranked[1].score) return Resolved({ranked.front()}, ranked);
  Grounding ambiguous;
  ambiguous.status = Grounding::Status::kAmbiguous;
  for (const Candidate& c : ranked) {
    if (c.score * kClearlyBetter > ranked.front().score) ambiguous.candidates.push_back(c);
  }
  return ambiguous;
}

}  // namespace

std::vector<Candidate> SortedCandidates(const std::map<std::string, double>& scores) {
  std::vector<Candidate> sorted;
  for (const auto& [id, score] : scores) sorted.push_back({id, score});
  std::stable_sort(sorted.begin(), sorted.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  return sorted;
}

Grounding Grounder::Ground(const Utterance& utterance, int index, double t, const GroundingContext& context) {
  if (const auto bound = context.bound.find(index); bound != context.bound.end()) {
    std::vector<Candidate> referents;
    for (const std::string& id : bound->second) referents.push_back({id, 1.0});
    return Resolved(referents, referents);
  }
  const Description& d = utterance.descriptions.at(static_cast<std::size_t>(index));
  if (d.join != Description::Join::kNone) return GroundJoined(utterance, d, t, context);
  if (d.determiner == Description::Determiner::kIt) return GroundPronoun(context, t);

  auto objects = memory_.PresentAt(t);
  if (!objects) return Failed(objects.error());
  if (d.colour && !colours_.Knows(*d.colour)) {
    return None("I have never seen anything " + *d.colour + ".");
  }
  Scores scores = ShapeAndColourFits(d, *objects);
  if (scores.empty()) return None("There is no " + KindPhrase(d) + ".");

  Grounding failure;
  for (const HistoryClause& clause : d.history) {
    if (!ApplyHistory(utterance, clause, t, context, scores, failure)) return failure;
  }
  if (scores.empty()) return None("I know of no " + Bare(d) + ".");
  for (int except : d.except) {
    if (!ApplyExcept(utterance, except, t, context, scores, failure)) return failure;
  }
  for (const SpatialClause& clause : d.spatial) {
    if (!ApplySpatial(utterance, clause, t, context, scores, failure)) return failure;
  }
  if (d.size) ApplySize(*d.size, *objects, scores);
  if (scores.empty()) return None("I know of no " + Bare(d) + ".");
  if (d.weight && !ApplyWeight(*d.weight, *objects, scores, failure)) return failure;

  std::vector<Candidate> ranked = SortedCandidates(scores);
  if (d.superlative || d.ordinal) return ApplyRank(utterance, d, t, context, *objects, std::move(ranked));
  if (d.count) return Counted(d, ranked);
  return Chosen(d.determiner, ranked);
}

Grounder::Scores Grounder::ShapeAndColourFits(const Description& d, const std::vector<ObjectRecord>& objects) const {
  Scores scores;
  for (const ObjectRecord& o : objects) {
    if (!ShapeFits(d.shape, o.shape)) continue;
    double score = 1.0;
    if (d.colour) {
      const double fit = colours_.Membership(*d.colour, o.rgb);
      if (fit < kMinColourFit) continue;
      score *= fit;
    }
    scores[o.id] = score;
  }
  return scores;
}

bool Grounder::ApplyExcept(const Utterance& utterance, int except, double t, const GroundingContext& context,
                           Scores& scores, Grounding& failure) {
  Grounding excluded = Ground(utterance, except, t, context);
  if (excluded.status == Grounding::Status::kFailed || excluded.status == Grounding::Status::kNeedsWeights) {
    return failure = excluded, false;
  }
  for (const Candidate& c : excluded.status == Grounding::Status::kResolved ? excluded.referents : excluded.candidates) {
    scores.erase(c.id);
  }
  return true;
}

bool Grounder::ApplyWeight(Description::Weight weight, const std::vector<ObjectRecord>& objects, Scores& scores,
                           Grounding& failure) const {
  std::vector<std::string> unknown;
  for (const auto& [id, score] : scores) {
    if (!Find(objects, id)->weight) unknown.push_back(id);
  }
  if (!unknown.empty()) return failure = NeedsWeights(unknown, SortedCandidates(scores)), false;
  const std::string wanted = weight == Description::Weight::kHeavy ? "heavy" : "light";
  std::string weighed;
  double extreme = 0.0;
  for (const auto& [id, score] : scores) {
    const double w = *Find(objects, id)->weight;
    weighed += (weighed.empty() ? "" : ", ") + id + " weighs " + Kilograms(w);
    extreme = wanted == "heavy" ? std::max(extreme, w) : (extreme == 0.0 ? w : std::min(extreme, w));
  }
  std::erase_if(scores, [&](const auto& entry) { return Find(objects, entry.first)->weight_category != wanted; });
  if (scores.empty()) return failure = None("None of them is " + wanted + ": " + weighed + "."), false;
  // Among several heavy ones, the heavier fits "heavy" better (and the lighter "light").
  for (auto& [id, score] : scores) {
    const double w = *Find(objects, id)->weight;
    score *= wanted == "heavy" ? w / extreme : extreme / w;
  }
  return true;
}

Grounding Grounder::GroundJoined(const Utterance& utterance, const Description& d, double t, const GroundingContext& context) {
  std::vector<Candidate> referents;
  std::string reasons;
  for (int part : d.parts) {
    Grounding g = Ground(utterance, part, t, context);
    if (d.join == Description::Join::kOr) {
      if (g.status == Grounding::Status::kNone) {
        reasons += (reasons.empty() ? "" : " ") + g.explanation;
        continue;
      }
      return g;  // the first alternative that exists (or needs asking about) wins
    }
    if (g.status != Grounding::Status::kResolved) return g;
    for (const Candidate& c : g.referents) {
      if (std::none_of(referents.begin(), referents.end(), [&](const Candidate& r) { return r.id == c.id; })) {
        referents.push_back(c);
      }
    }
  }
  if (d.join == Description::Join::kOr) return None(reasons);
  return Resolved(referents, referents);
}

Grounding Grounder::GroundPronoun(const GroundingContext& context, double t) {
  std::vector<std::string> ids = context.it;
  if (ids.empty()) {
    // Without a conversation, "it" is what the robot last acted on: the memory of its acts.
    EventRecord latest;
    for (const char* type : {"touched", "grasped", "weighed", "released"}) {
      auto events = memory_.Events(type);
      if (!events) return Failed(events.error());
      for (const EventRecord& e : *events) {
        if (e.t <= t && e.t >= latest.t && !e.object.empty()) latest = e;
      }
    }
    if (latest.object.empty()) return None("I don't know what \"it\" is: name the object, for example \"the red ball\".");
    ids.push_back(latest.object);
  }
  auto objects = memory_.PresentAt(t);
  if (!objects) return Failed(objects.error());
  std::vector<Candidate> referents;
  for (const std::string& id : ids) {
    if (!Find(*objects, id)) return None(id + " is gone from the table.");
    referents.push_back({id, 1.0});
  }
  return Resolved(referents, referents);
}

std::optional<double> Grounder::Resolve(const TimeRef& time, const Utterance& utterance, double now,
                                        const GroundingContext& context, std::string& why) {
  switch (time.kind) {
    case TimeRef::Kind::kNow:
    case TimeRef::Kind::kPast: return now;
    case TimeRef::Kind::kFuture: return now + time.seconds;
    case TimeRef::Kind::kStart: {
      auto start = memory_.Start();
      if (!start) return why = start.error().message, std::nullopt;
      return *start;
    }
    case TimeRef::Kind::kAgo:
      if (time.seconds > now) {
        why = "I remember only the last " + Seconds(now) + "; " + Seconds(time.seconds) + " ago is before that.";
        return std::nullopt;
      }
      return now - time.seconds;
    case TimeRef::Kind::kAt:
      if (time.seconds > now) {
        why = "It is only " + Seconds(now) + " into the episode; t=" + Seconds(time.seconds) + " has not come yet.";
        return std::nullopt;
      }
      return time.seconds;
    case TimeRef::Kind::kBeforeEvent:
    case TimeRef::Kind::kAfterEvent: break;
  }
  std::string object;
  if (time.event_object >= 0) {
    Grounding g = Ground(utterance, time.event_object, now, context);
    if (g.status != Grounding::Status::kResolved || g.referents.size() != 1) {
      why = g.explanation.empty() ? "I am not sure which object you mean." : g.explanation;
      return std::nullopt;
    }
    object = g.referents.front().id;
  } else if (!context.it.empty()) {
    object = context.it.front();
  }
  auto events = memory_.Events(EventType(time.event));
  if (!events) return why = events.error().message, std::nullopt;
  const EventRecord* latest = nullptr;
  for (const EventRecord& e : *events) {
    if (e.t <= now && (object.empty() || e.object == object)) latest = &e;
  }
  if (latest == nullptr) {
    why = "That has not happened: no " + EventType(time.event) + " event" + (object.empty() ? "" : " for " + object) + ".";
    return std::nullopt;
  }
  // Just before the act began to matter, and once it had settled.
  return time.kind == TimeRef::Kind::kBeforeEvent ? std::max(0.0, latest->t - 0.5) : std::min(now, latest->t + 1.0);
}

std::expected<std::vector<std::string>, Grounding> Grounder::References(const Utterance& utterance,
                                                                        const std::vector<int>& refs, double t,
                                                                        const GroundingContext& context) {
  std::vector<std::string> ids;
  for (int ref : refs) {
    Grounding g = Ground(utterance, ref, t, context);
    if (g.status != Grounding::Status::kResolved) return std::unexpected(g);
    ids.push_back(g.referents.front().id);
  }
  return ids;
}

std::expected<Grounder::Scores, ApiError> Grounder::SpatialAt(const SpatialClause& clause,
                                                              const std::vector<std::string>& refs, double t) {
  // A body named as the reference ("near me", "between you and the red block") is the
  // viewer's: the relation's "viewer" ref.
  const bool between_body = clause.relation == Relation::kBetween && refs.size() == 1;
  const bool body_ref = clause.body && (refs.empty() || between_body);
  const Perspective perspective = body_ref ? *clause.body : clause.viewer;
  std::string viewer = "viewer=user";
  if (perspective == Perspective::kRobot) {
    // The robot's own left is its body's: the body faces +x in W (the table frame: +x from the
    // robot's base toward the user, +y the robot's left), while its head camera often looks
    // straight down, where the gaze gives no left at all.
    auto head = memory_.RobotHeadAt(t);
    if (!head) return std::unexpected(head.error());
    char eye[128];
    std::snprintf(eye, sizeof eye, "eye=%.4f,0,%.4f&look=%.4f,0,%.4f", (*head)[0], (*head)[2], (*head)[0] + 1.0, (*head)[2]);
    viewer = eye;
  }
  std::string ref = refs.empty() ? "viewer" : refs[0];
  std::string ref2 = refs.size() > 1 ? refs[1] : std::string();
  if (between_body) ref2 = std::exchange(ref, "viewer");
  auto hits = memory_.Relation(t, viewer, RelationName(clause.relation), ref, ref2);
  if (!hits) return std::unexpected(hits.error());
  Scores scores;
  for (const RelationHit& hit : *hits) {
    if (hit.score > 0.0) scores[hit.id] = std::min(1.0, hit.score / kFullFit);
  }
  return scores;
}

bool Grounder::ApplySpatial(const Utterance& utterance, const SpatialClause& clause, double t,
                            const GroundingContext& context, Scores& scores, Grounding& failure) {
  auto refs = References(utterance, clause.refs, t, context);
  if (!refs) return failure = refs.error(), false;
  for (const std::string& ref : *refs) scores.erase(ref);  // nothing is left of itself

  if (clause.time.kind != TimeRef::Kind::kPast) {
    std::string why;
    const std::optional<double> at = Resolve(clause.time, utterance, t, context, why);
    if (!at) return failure = None(why), false;
    auto fit = SpatialAt(clause, *refs, *at);
    if (!fit) {
      failure = NotKnownThen(fit.error()) ? None(fit.error().message) : Failed(fit.error());
      return false;
    }
    for (auto& [id, score] : scores) score *= fit->contains(id) ? fit->at(id) : 0.0;
    std::erase_if(scores, [](const auto& entry) { return entry.second <= 0.0; });
    return true;
  }

  // "that was on my left": the best fit at any moment looked back on...
  auto start = memory_.Start();
  if (!start) return failure = Failed(start.error()), false;
  const double span = t - *start;
  const int samples = std::clamp(static_cast<int>(span / kPastSampleSpacing), 1, kMaxPastSamples);
  Scores past;
  for (int i = 0; i < samples; ++i) {
    auto fit = SpatialAt(clause, *refs, *start + span * i / samples);
    if (!fit) {
      if (NotKnownThen(fit.error())) continue;
      return failure = Failed(fit.error()), false;
    }
    for (const auto& [id, score] : *fit) past[id] = std::max(past[id], score);
  }
  // ...and, as the past tense implies, preferably where it no longer holds.
  auto now = SpatialAt(clause, *refs, t);
  Scores changed;
  for (const auto& [id, score] : scores) {
    if (past.contains(id) && !(now && now->contains(id))) changed[id] = score * past[id];
  }
  if (!changed.empty()) {
    scores = changed;
    return true;
  }
  for (auto& [id, score] : scores) score *= past.contains(id) ? past[id] : 0.0;
  std::erase_if(scores, [](const auto& entry) { return entry.second <= 0.0; });
  return true;
}

bool Grounder::ApplyHistory(const Utterance& utterance, const HistoryClause& clause, double t,
                            const GroundingContext& context, Scores& scores, Grounding& failure) {
  std::set<std::string> fits;
  if (clause.kind == HistoryClause::Kind::kHeldByRobot && clause.time.kind != TimeRef::Kind::kPast) {
    std::string why;
    const std::optional<double> at = Resolve(clause.time, utterance, t, context, why);
    if (!at) return failure = None(why), false;
    auto held = memory_.HeldAt(*at);
    if (!held) return failure = Failed(held.error()), false;
    if (*held) fits.insert(**held);
  } else {
    const char* type = clause.kind == HistoryClause::Kind::kHeldByRobot       ? "grasped"
                       : clause.kind == HistoryClause::Kind::kMovedByUser     ? "moved_by_user"
                       : clause.kind == HistoryClause::Kind::kTouchedByRobot  ? "touched"
                       : clause.kind == HistoryClause::Kind::kReleasedByRobot ? "released"
                                                                               : "weighed";
    double from = 0.0;
    if (clause.time.kind != TimeRef::Kind::kPast) {
      std::string why;
      const std::optional<double> at = Resolve(clause.time, utterance, t, context, why);
      if (!at) return failure = None(why), false;
      from = *at;  // "that I moved 5 seconds ago": since then
    }
    auto events = memory_.Events(type);
    if (!events) return failure = Failed(events.error()), false;
    for (const EventRecord& e : *events) {
      if (e.t >= from && e.t <= t) fits.insert(e.object);
    }
  }
  std::erase_if(scores, [&](const auto& entry) { return !fits.contains(entry.first); });
  return true;
}

void Grounder::ApplySize(Description::Size size, const std::vector<ObjectRecord>& objects, Scores& scores) const {
  double smallest = 0.0, largest = 0.0;
  for (const auto& [id, score] : scores) {
    const double v = Find(objects, id)->Volume();
    smallest = smallest == 0.0 ? v : std::min(smallest, v);
    largest = std::max(largest, v);
  }
  // Sizes that are the same to vision: the word then tells them nothing apart.
  if (largest < kSameRatio * smallest) return;
  for (auto& [id, score] : scores) {
    const double relative = (Find(objects, id)->Volume() - smallest) / (largest - smallest);
    score *= size == Description::Size::kLarge ? relative : 1.0 - relative;
  }
  // Keep the half that fits: "the big ball" is the bigger of two, not both.
  double best = 0.0;
  for (const auto& [id, score] : scores) best = std::max(best, score);
  std::erase_if(scores, [&](const auto& entry) { return entry.second < 0.5 * best; });
}

Grounding Grounder::ApplyRank(const Utterance& utterance, const Description& d, double t,
                              const GroundingContext& context, const std::vector<ObjectRecord>& objects,
                              std::vector<Candidate> ranked) {
  // Each candidate's measure: larger is "more" (bigger, further left, nearer, heavier).
  std::map<std::string, double> measure;
  double tie = 0.0;  //!< a gap below this between the first two is a tie
  const std::optional<Superlative> superlative = d.superlative;
  if (!superlative || *superlative == Superlative::kLeftmost || *superlative == Superlative::kRightmost) {
    auto frame = memory_.UserFrame(t);
    if (!frame) return None("I have not seen you yet, so I do not know your left from your right.");
    const double sign = superlative == Superlative::kRightmost ? -1.0 : 1.0;
    for (const Candidate& c : ranked) measure[c.id] = sign * frame->InView(Find(objects, c.id)->position)[1];
    tie = 0.02;
  } else if (*superlative == Superlative::kBiggest || *superlative == Superlative::kSmallest) {
    for (const Candidate& c : ranked) {
      const double v = Find(objects, c.id)->Volume();
      measure[c.id] = *superlative == Superlative::kBiggest ? std::log(v) : -std::log(v);
    }
    tie = std::log(kSameRatio);
  } else if (*superlative == Superlative::kHeaviest || *superlative == Superlative::kLightest) {
    std::vector<std::string> unknown;
    for (const Candidate& c : ranked) {
      if (!Find(objects, c.id)->weight) unknown.push_back(c.id);
    }
    if (!unknown.empty() && ranked.size() > 1) return NeedsWeights(unknown, ranked);
    for (const Candidate& c : ranked) {
      const double w = Find(objects, c.id)->weight.value_or(1.0);
      measure[c.id] = *superlative == Superlative::kHeaviest ? std::log(w) : -std::log(w);
    }
    tie = std::log(kSameWeightRatio);
  } else {
    // Nearest or farthest: from a body or from an object.
    Point from{};
    const SpatialClause& ref = d.superlative_ref.value_or(SpatialClause{});
    if (!ref.refs.empty()) {
      auto refs = References(utterance, ref.refs, t, context);
      if (!refs) return refs.error();
      auto all = memory_.PresentAt(t);
      if (!all) return Failed(all.error());
      from = Find(*all, refs->front())->position;
      std::erase_if(ranked, [&](const Candidate& c) { return c.id == refs->front(); });
    } else if (ref.body.value_or(Perspective::kSpeaker) == Perspective::kRobot) {
      auto head = memory_.RobotHeadAt(t);
      if (!head) return Failed(head.error());
      from = *head;
    } else {
      auto head = memory_.UserHeadAt(t);
      if (!head) return Failed(head.error());
      if (!*head) return None("I have not seen you yet, so I do not know where you are.");
      from = **head;
    }
    for (const Candidate& c : ranked) {
      const double distance = PlanarDistance(Find(objects, c.id)->position, from);
      measure[c.id] = *superlative == Superlative::kNearest ? -distance : distance;
    }
    tie = 0.02;
  }
  if (ranked.empty()) return None("I know of no " + Bare(d) + ".");
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](const Candidate& a, const Candidate& b) { return measure[a.id] > measure[b.id]; });
  if (d.ordinal) {
    const std::size_t n = static_cast<std::size_t>(*d.ordinal);
    if (n == 0 || n > ranked.size()) {
      return None("There " + std::string(ranked.size() == 1 ? "is only one " : "are only " + std::to_string(ranked.size()) + " ") +
                  KindPhrase(d) + (ranked.size() == 1 ? "" : "s") + ".");
    }
    return Resolved({ranked[n - 1]}, ranked);
  }
  if (ranked.size() > 1 && measure[ranked[0].id] - measure[ranked[1].id] < tie) {
    Grounding ambiguous;
    ambiguous.status = Grounding::Status::kAmbiguous;
    ambiguous.candidates = {ranked[0], ranked[1]};
    return ambiguous;
  }
  return Resolved({ranked.front()}, ranked);
}

}  // namespace simrip::language
