// SimRip — the grammar's rules for noun phrases ("the heavy blue block that was on my left"),
// their clauses (spatial, relative, history, superlative references) and time phrases.
#include "clients/language/parser_grammar.hpp"

#include <cmath>

namespace simrip::language::parsing {
namespace {

bool IsDistance(Superlative superlative) {
  return superlative == Superlative::kNearest || superlative == Superlative::kFarthest;
}

bool IsDescriptionWord(std::string_view word) {
  return IsColourWord(word) || SizeWord(word) || WeightWord(word) || OrdinalWord(word) ||
         SuperlativeWord(word) || ShapeNoun(word);
}

}  // namespace

std::size_t Parser::PronounLength() const {
  if (At("that one") || At("this one")) return 2;
  if (AtAny({"it", "them", "they"})) return 1;
  if ((At("that") || At("this")) && !IsDescriptionWord(Word(1))) return 1;
  return 0;
}

std::optional<int> Parser::CountHere() const {
  if (AtEnd() || !tokens_[pos_].number) return std::nullopt;
  const double n = *tokens_[pos_].number;
  if (n < 2 || n > kMaxCount || n != std::floor(n) || !IsDescriptionWord(Word(1))) return std::nullopt;
  return static_cast<int>(n);
}

bool Parser::AtNounPhrase() const {
  return PronounLength() > 0 || IsDescriptionWord(Word()) || CountHere() ||
         AtAny({"the", "a", "an", "any", "some", "all", "every", "each", "both", "these", "those"});
}

// A noun phrase with its "and"/"or" alternatives and "except" exclusions.
int Parser::ParseObject(std::string_view after, const NounOptions& options) {
  const std::size_t start = pos_;
  const std::optional<int> first = TryParseSingle(options);
  if (!first) FailExpectedObject(after);
  if (options.single) return *first;
  ParseExcept(*first);
  NounOptions part = options;
  if (Desc(*first).shape != Shape::kAny) part.one_shape = Desc(*first).shape;
  std::vector<int> parts = {*first};
  ParseCommaItems(parts, part);
  if (!AtConjunction("and") && !AtConjunction("or")) return *first;
  const std::string connector(Word());
  Description joined;
  joined.join = connector == "and" ? Description::Join::kAnd : Description::Join::kOr;
  joined.parts = std::move(parts);
  while (AtConjunction(connector)) {
    ++pos_;
    const std::optional<int> next = TryParseSingle(part);
    if (!next) FailExpectedObject(connector);
    ParseExcept(*next);
    joined.parts.push_back(*next);
  }
  joined.text = Said(start);
  return Add(std::move(joined));
}

// "the red block, the green ball and the blue ball": the objects after commas join `parts`
// only when an "and" or "or" ends the list (", the blue one" alone may be a correction).
// "one" stands for the shape named last ("the red block, the green ball and the blue one").
void Parser::ParseCommaItems(std::vector<int>& parts, NounOptions& part) {
  Parser trial = *this;
  NounOptions options = part;
  std::vector<int> items;
  while (trial.Accept(kComma)) {
    if (trial.AtConjunction("and") || trial.AtConjunction("or")) break;  // "X, Y, and Z"
    if (!trial.AtNounPhrase() || trial.AtAction(0, false)) return;
    std::optional<int> item;
    try {
      item = trial.TryParseSingle(options);
    } catch (const Failure&) {
      return;
    }
    if (!item) return;
    trial.ParseExcept(*item);
    items.push_back(*item);
    if (trial.Desc(*item).shape != Shape::kAny) options.one_shape = trial.Desc(*item).shape;
  }
  if (items.empty() || (!trial.AtConjunction("and") && !trial.AtConjunction("or"))) return;
  *this = std::move(trial);
  part = options;
  parts.insert(parts.end(), items.begin(), items.end());
}

// "and" joins objects unless a new command follows ("touch X and pick up Y", "and then",
// "and don't drop it").
bool Parser::AtConjunction(std::string_view connector) const {
  return At(connector) && !At("then", 1) && !At("rather", 1) && !AtAction(1, false) && !At("do not", 1);
}

void Parser::ParseExcept(int head) {
  const std::size_t start = pos_;
  if (!AcceptAny({"except for", "except", "but not", "but", "other than", "apart from", "besides"})) {
    return;
  }
  NounOptions part = Single();
  if (Desc(head).shape != Shape::kAny) part.one_shape = Desc(head).shape;
  do {
    const std::optional<int> excluded = TryParseSingle(part);
    if (!excluded) FailExpectedObject(Said(start));
    Desc(head).except.push_back(*excluded);
  } while (AtConjunction("and") && Accept("and"));
  Desc(head).text += ' ';
  Desc(head).text += Said(start);
}

std::optional<int> Parser::TryParseSingle(const NounOptions& options) {
  const std::size_t start = pos_;
  if (const std::size_t pronoun = PronounLength()) {
    pos_ += pronoun;
    if (antecedent_ >= 0) return antecedent_;
    Description it;
    it.determiner = Determiner::kIt;
    it.text = Said(start);
    return Add(std::move(it));
  }
  Description description;
  description.determiner = options.bare;
  const bool determined = ParseDeterminer(description);
  const bool definite = determined && description.determiner == Determiner::kThe;
  description.count = CountHere();
  if (description.count) ++pos_;
  bool modified = description.count.has_value();
  while (ParsePremodifier(description)) modified = true;
  const std::optional<NounWord> noun = ShapeNoun(Word());
  if (noun) {
    ++pos_;
    description.shape = noun->anaphoric
                            ? options.one_shape.value_or(last_shape_.value_or(Shape::kAny))
                            : noun->shape;
    if (noun->plural) description.determiner = Determiner::kAll;
    if (!noun->anaphoric && noun->shape != Shape::kAny) last_shape_ = noun->shape;
  } else if (!modified) {
    if (!determined) return std::nullopt;
    FailExpectedObject(Said(start));
  }
  if (description.count) description.determiner = definite ? Determiner::kThe : Determiner::kA;
  std::vector<std::size_t> untensed;
  ParsePostmodifiers(description, options, untensed);
  DefaultDistanceReference(description);
  if (description.count && (description.superlative || description.ordinal)) {
    Fail(Concat({"I can pick out the one that ranks first, not ", Quoted(Said(start))}));
  }
  description.text = Said(start);
  const int index = Add(std::move(description));
  for (std::size_t clause : untensed) untensed_.emplace_back(index, clause);
  return index;
}

// "the closest ball" with no reference named: closest to the speaker.
void Parser::DefaultDistanceReference(Description& description) {
  if (!description.superlative || !IsDistance(*description.superlative) || description.superlative_ref) return;
  SpatialClause from_me;
  from_me.relation = *description.superlative == Superlative::kNearest ? Relation::kClosestTo : Relation::kFar;
  from_me.body = Perspective::kSpeaker;
  description.superlative_ref = std::move(from_me);
}

bool Parser::ParseDeterminer(Description& description) {
  if (Accept("the") || AcceptAny({"that", "this"})) {
    description.determiner = Determiner::kThe;
  } else if (AcceptAny({"a", "an", "any", "some"})) {
    description.determiner = Determiner::kA;
  } else if (AcceptAny({"all of the", "all the", "all", "every", "each", "both of the", "both the",
                        "both", "these", "those"})) {
    description.determiner = Determiner::kAll;
  } else {
    return false;
  }
  return true;
}

bool Parser::ParsePremodifier(Description& description) {
  const std::string_view word = Word();
  if (IsColourWord(word)) {
    description.colour = std::string(word);
  } else if (const auto size = SizeWord(word)) {
    description.size = size;
  } else if (const auto weight = WeightWord(word)) {
    description.weight = weight;
  } else if (const auto ordinal = OrdinalWord(word)) {
    description.ordinal = ordinal;
  } else if (const auto superlative = SuperlativeWord(word)) {
    description.superlative = superlative;
  } else {
    return false;
  }
  ++pos_;
  return true;
}

// Clauses after the noun; `untensed` collects the reduced ones, which take a question's time.
void Parser::ParsePostmodifiers(Description& description, const NounOptions& options,
                                std::vector<std::size_t>& untensed) {
  for (;;) {
    if (ParseSuperlativeReference(description) || ParseRelativeClause(description) ||
        ParseHistory(description)) {
      continue;
    }
    const std::optional<SpatialPhrase> phrase = MatchSpatial(Rest());
    if (!phrase) return;
    if (options.leaves_destination && phrase->reference != SpatialPhrase::Reference::kViewerSide) {
      return;  // "put the ball next to the block": where to put it
    }
    SpatialClause clause = ParseSpatial();
    std::optional<TimeRef> time = in_question_subject_ ? std::nullopt : TryParseTime();
    if (time) {
      clause.time = *time;
    } else {
      untensed.push_back(description.spatial.size());
    }
    description.spatial.push_back(std::move(clause));
  }
}

// "the one closest to me", "the ball farthest from the red block", "the closest ball to you".
bool Parser::ParseSuperlativeReference(Description& description) {
  const std::size_t start = pos_;
  std::optional<Superlative> superlative =
      description.superlative_ref ? std::nullopt : description.superlative;
  if (const auto word = SuperlativeWord(Word()); word && IsDistance(*word)) {
    superlative = word;
    ++pos_;
  }
  const bool reference = superlative && IsDistance(*superlative) && !MatchSpatial(Rest()) &&
                         (AcceptAny({"to", "away from", "from"}) || At("me") || At("you"));
  if (!reference) {
    pos_ = start;
    return false;
  }
  SpatialClause clause;
  clause.relation = *superlative == Superlative::kNearest ? Relation::kClosestTo : Relation::kFar;
  ParseReference(clause, Said(start));
  description.superlative = superlative;
  description.superlative_ref = std::move(clause);
  return true;
}

// "that is on my left", "which was left of the red ball at the start", "that you touched",
// "that is heavy"; negated, "that is not red", "that was not on my left": every object the
// clause holds for is excluded, as "except" would.
bool Parser::ParseRelativeClause(Description& description) {
  const std::size_t start = pos_;
  if (!AcceptAny({"that", "which", "who"})) return false;
  if (ParseHistory(description)) return true;
  TimeRef tense;
  if (AcceptAny({"was", "were"})) {
    tense.kind = TimeKind::kPast;
  } else if (!AcceptAny({"is", "are"})) {
    pos_ = start;
    return false;
  }
  const bool negated = Accept("not");
  Description excluded;
  excluded.determiner = Determiner::kAll;
  excluded.shape = description.shape;
  Description& clause = negated ? excluded : description;
  if (ParsePredicate(clause, start)) clause.spatial.back().time = TryParseTime().value_or(tense);
  if (negated) {
    excluded.text = Said(start);
    description.except.push_back(Add(std::move(excluded)));
  }
  return true;
}

// "(that) you were holding", "(that) I moved", "you touched 5 seconds ago".
bool Parser::ParseHistory(Description& description) {
  const std::size_t start = pos_;
  const bool by_user = Accept("i");
  if (!by_user && !Accept("you")) return false;
  AcceptAny({"have", "had", "just"});
  const std::optional<EventMatch> event = MatchEvent(Rest(), by_user);
  if (!event) {
    pos_ = start;
    return false;
  }
  pos_ += event->length;
  if (!event->particle.empty()) Accept(event->particle);
  HistoryClause history;
  if (event->event == "touched") {
    history.kind = HistoryClause::Kind::kTouchedByRobot;
  } else if (event->event == "grasped") {
    history.kind = HistoryClause::Kind::kHeldByRobot;
  } else if (event->event == "weighed") {
    history.kind = HistoryClause::Kind::kWeighedByRobot;
  } else if (event->event == "released") {
    history.kind = HistoryClause::Kind::kReleasedByRobot;
  } else {
    history.kind = HistoryClause::Kind::kMovedByUser;  // the only act of the user's
  }
  history.time.kind = event->present ? TimeKind::kNow : TimeKind::kPast;
  if (const std::optional<TimeRef> time = TryParseTime()) history.time = *time;
  description.history.push_back(std::move(history));
  return true;
}

// A clause MatchSpatial found here: "on my left", "left of X", "behind you", "between X and Y".
SpatialClause Parser::ParseSpatial() {
  const SpatialPhrase phrase = *MatchSpatial(Rest());
  const std::size_t start = pos_;
  pos_ += phrase.length;
  SpatialClause clause;
  clause.relation = phrase.relation;
  if (phrase.viewer) clause.viewer = *phrase.viewer;
  if (phrase.reference == SpatialPhrase::Reference::kObject) {
    ParseReference(clause, Said(start));
  } else if (phrase.reference == SpatialPhrase::Reference::kTwoObjects) {
    ParseReference(clause, Said(start));  // "between me and the red block": one may be a body
    if (!Accept("and")) {
      Fail(Concat({"I expected 'and' and a second object after ", Quoted(Said(start))}));
    }
    ParseReference(clause, "and");
    if (clause.refs.empty()) {
      Fail(Concat({"I can tell what is between two objects, or between you or me and an object, but not ",
                   Quoted(Said(start))}));
    }
  }
  if (const std::optional<ViewpointPhrase> viewpoint = MatchViewpoint(Rest())) {
    clause.viewer = viewpoint->viewer;
    pos_ += viewpoint->length;
  }
  return clause;
}

// The reference of a relation: the speaker's or the robot's body, or an object.
void Parser::ParseReference(SpatialClause& clause, std::string_view after) {
  if (AcceptAny({"me", "myself"})) {
    clause.body = Perspective::kSpeaker;
  } else if (AcceptAny({"you", "yourself"})) {
    clause.body = Perspective::kRobot;
  } else {
    clause.refs.push_back(ParseObject(after, Single()));
  }
}

// --- Time.

std::optional<TimeRef> Parser::TryParseTime() {
  const std::size_t start = pos_;
  TimeRef time;
  if (AcceptAny({"at the start of the episode", "at the start", "at the beginning",
                 "in the beginning", "at first"})) {
    time.kind = TimeKind::kStart;
    return time;
  }
  if (AcceptAny({"earlier", "previously", "before that"})) {
    time.kind = TimeKind::kPast;
    return time;
  }
  if ((At("before") || At("after")) && (At("you", 1) || At("i", 1))) return ParseEventTime();
  if (Accept("at")) {
    time.kind = TimeKind::kAt;  // "at 12 seconds", "at time 12", "at t=12"
    Accept("time");
    if (Accept("t") && !Accept("=")) {
      pos_ = start;
      return std::nullopt;
    }
  } else {
    time.kind = Accept("in") ? TimeKind::kFuture : TimeKind::kAgo;
  }
  std::optional<double> amount;
  if (At("a") && TimeUnit(Word(1))) {
    amount = 1.0;  // "a second ago"
    ++pos_;
  } else if (!AtEnd() && tokens_[pos_].number) {
    amount = tokens_[pos_++].number;
  }
  const std::optional<double> unit = amount ? TimeUnit(Word()) : std::nullopt;
  if (unit) ++pos_;
  const bool complete = amount && (time.kind == TimeKind::kAt ||
                                   (unit && (time.kind == TimeKind::kFuture || Accept("ago"))));
  if (!complete) {
    pos_ = start;
    return std::nullopt;
  }
  time.seconds = *amount * unit.value_or(1.0);
  return time;
}

// "before you touched it", "after you picked up the red ball", "before I moved it".
TimeRef Parser::ParseEventTime() {
  const std::size_t start = pos_;
  TimeRef time;
  time.kind = Accept("before") ? TimeKind::kBeforeEvent : TimeKind::kAfterEvent;
  if (time.kind == TimeKind::kAfterEvent) Accept("after");
  const bool by_user = Accept("i");
  if (!by_user) Accept("you");
  AcceptAny({"have", "had", "just"});
  const std::optional<EventMatch> event = MatchEvent(Rest(), by_user);
  if (!event) {
    Fail(Concat({"I expected what happened after ", Quoted(Said(start)),
                 ", such as 'you touched it' or 'I moved it'"}));
  }
  const std::size_t act = pos_;
  pos_ += event->length;
  time.event = event->event;
  if (const std::size_t pronoun = PronounLength()) {
    pos_ += pronoun;
    time.event_object = antecedent_;
  } else if (AtNounPhrase()) {
    time.event_object = ParseObject(Said(act), Single());
  }
  if (!event->particle.empty()) Accept(event->particle);
  return time;
}

}  // namespace simrip::language::parsing
