// SimRip — the natural-language parser (see parser.hpp): Parse itself, and the grammar's rules
// for commands and questions (parser_grammar.hpp; noun phrases are in parser_phrases.cpp).
#include "clients/language/parser.hpp"

#include "clients/language/parser_grammar.hpp"

namespace simrip::language {
namespace parsing {

Utterance Parser::Run() {
  if (AtAny({"where", "what", "which", "how", "is", "are", "was", "were",
             "do you see", "can you see", "did you see"})) {
    ParseQuestion();
  } else {
    ParseCommands();
  }
  if (!AtEnd()) FailHere();
  return std::move(utterance_);
}

// --- Commands.

bool Parser::AtAction(std::size_t ahead, bool gerund) const {
  while (MannerWord(Word(ahead)) || Word(ahead) == "very") ++ahead;
  return MatchVerb(Rest(ahead), gerund).has_value();
}

void Parser::ParseManner(Action& action) {
  for (;;) {
    if (At("very") && MannerWord(Word(1))) ++pos_;
    const std::optional<Manner> manner = MannerWord(Word());
    if (!manner) return;
    action.manner = *manner;
    ++pos_;
  }
}

void Parser::ParseCommands() {
  if (Accept("if")) ParseCondition(false);
  std::vector<Action> afterwards;  // "before doing A, do B": A comes after B
  int companion = -1;
  for (bool prefixed = true; prefixed;) {
    if (At("before") && AtAction(1, true)) {
      ++pos_;
      afterwards.push_back(ParseVerbPhrase(true));
    } else if (At("after") && AtAction(1, true)) {
      ++pos_;
      utterance_.actions.push_back(ParseVerbPhrase(true));
    } else if (Accept("instead of")) {
      ParseReplaced();
    } else if (AcceptAny({"together with", "along with"})) {
      companion = ParseObject("together with");
    } else {
      prefixed = false;
    }
    if (prefixed) Accept(kComma);
  }
  if (!AtAction(0, false)) {
    Fail(AtEnd() ? std::string("I expected something to do, such as 'touch the red ball'")
                 : Concat({"I expected something to do, such as 'touch' or 'pick up', not ",
                           Quoted(Word())}));
  }
  ParseActionItem(companion);
  while (ParseNextItem()) {
  }
  for (Action& action : afterwards) utterance_.actions.push_back(std::move(action));
  const std::size_t before_if = pos_;
  Accept(kComma);
  if (Accept("if")) {
    ParseCondition(true);
  } else {
    pos_ = before_if;
  }
}

// "if there is (no) green ball, ..." or, after the commands, "... if there is one".
void Parser::ParseCondition(bool trailing) {
  if (!AcceptAny({"there is", "there are"})) FailHere();
  Condition condition;
  condition.negated = AcceptAny({"no", "not any", "not a", "not an", "not"});
  const std::size_t anaphor = pos_;
  if (trailing && AcceptAny({"one", "any", "some", "it", "them"}) && AtEnd() && antecedent_ >= 0) {
    condition.description = antecedent_;
  } else {
    pos_ = anaphor;
    NounOptions options;
    options.bare = Determiner::kA;
    condition.description = ParseObject("there is", options);
  }
  utterance_.condition = condition;
  antecedent_ = condition.description;
  if (!trailing) {
    Accept(kComma);
    Accept("then");
  }
}

// "instead of X" / "instead of touching X": parsed, kept in the table, not done.
void Parser::ParseReplaced() {
  const int antecedent = antecedent_;
  if (AtAction(0, true)) {
    ParseVerbPhrase(true);
  } else {
    ParseObject("instead of");
  }
  antecedent_ = antecedent;
}

void Parser::ParseActionItem(int companion) {
  Action action = ParseVerbPhrase(false);
  std::optional<Action> earlier, later;
  for (;;) {
    if (At("before") && AtAction(1, true)) {
      ++pos_;
      later = ParseVerbPhrase(true);
    } else if (At("after") && AtAction(1, true)) {
      ++pos_;
      earlier = ParseVerbPhrase(true);
    } else if (Accept("instead of")) {
      ParseReplaced();
    } else if (AcceptAny({"together with", "along with"})) {
      companion = ParseObject("together with");
    } else if (!Accept("instead")) {
      break;
    }
  }
  if (companion >= 0) action.object = JoinAnd(action.object, companion);
  if (earlier) utterance_.actions.push_back(std::move(*earlier));
  utterance_.actions.push_back(std::move(action));
  if (later) utterance_.actions.push_back(std::move(*later));
}

int Parser::JoinAnd(int first, int second) {
  if (first < 0) return second;
  Description joined;
  joined.join = Description::Join::kAnd;
  joined.parts = {first, second};
  joined.text = Concat({Desc(first).text, " and ", Desc(second).text});
  antecedent_ = Add(std::move(joined));
  return antecedent_;
}

// The next command after ",", "and", "then": a verb phrase, a correction, or (after "then")
// a new object for the same verb ("touch X and then Y").
bool Parser::ParseNextItem() {
  const std::size_t start = pos_;
  if (ParseCorrection()) return true;
  AcceptAny({kComma, kDash});
  Accept("and");
  const bool then = Accept("then");
  if (pos_ > start && AtAction(0, false)) {
    ParseActionItem(-1);
    return true;
  }
  if (then && AtNounPhrase()) {
    Action next;
    next.verb = utterance_.actions.back().verb;
    next.object = ParseObject("then");
    antecedent_ = next.object;
    utterance_.actions.push_back(std::move(next));
    return true;
  }
  pos_ = start;
  return false;
}

// "— no — the blue one", ", I mean the blue one", "no, wait, weigh it instead": a noun phrase
// replaces the last action's object ("one" keeping its shape), a verb phrase the action.
bool Parser::ParseCorrection() {
  const std::size_t start = pos_;
  std::optional<std::size_t> marker;
  for (;;) {
    while (AcceptAny({kComma, kDash})) {
    }
    const std::size_t length = MatchCorrectionMarker(Rest());
    if (length == 0) break;
    marker = pos_;
    pos_ += length;
  }
  if (!marker || utterance_.actions.empty()) {
    pos_ = start;
    return false;
  }
  const std::string said = Said(*marker);
  while (AcceptAny({kComma, kDash})) {
  }
  utterance_.corrected = true;
  if (AtAction(0, false)) {
    utterance_.actions.back() = ParseVerbPhrase(false);
  } else {
    NounOptions options;
    const int replaced = utterance_.actions.back().object;
    if (replaced >= 0 && Desc(replaced).shape != Shape::kAny) {
      options.one_shape = Desc(replaced).shape;
    }
    const int object = ParseObject(said, options);
    utterance_.actions.back().object = object;
    antecedent_ = object;
  }
  Accept("instead");
  return true;
}

Action Parser::ParseVerbPhrase(bool gerund) {
  Action action;
  ParseManner(action);
  const std::optional<VerbMatch> verb = MatchVerb(Rest(), gerund);
  if (!verb) FailHere();
  const std::size_t start = pos_;
  pos_ += verb->length;
  action.verb = verb->verb;
  const std::string said = Said(start);
  ParseManner(action);
  if (action.verb == Action::Verb::kPut) {
    ParsePut(action, said);
  } else if (action.verb != Action::Verb::kDrop || AtNounPhrase()) {
    action.object = ParseObject(said);
    if (!verb->particle.empty() && !Accept(verb->particle)) {
      Fail(Concat({"I expected ", Quoted(verb->particle), " after ", Quoted(Said(start))}));
    }
    if (action.verb == Action::Verb::kTouch && Accept("with")) {
      action.instrument = ParseObject("with");
    }
  }
  ParseManner(action);
  if (action.object >= 0) antecedent_ = action.object;
  return action;
}

// put X on/next to/between Y (and Z)/..., put X down, put down X.
void Parser::ParsePut(Action& action, const std::string& verb) {
  if (Accept("down")) {
    action.object = ParseObject(Concat({verb, " down"}));
    return;
  }
  NounOptions options;
  options.leaves_destination = true;
  action.object = ParseObject(verb, options);
  ParseManner(action);
  if (Accept("down")) return;
  const std::optional<PutPhrase> put = MatchPutRelation(Rest());
  if (!put) {
    Fail(Concat({"I expected where to put ", Quoted(Desc(action.object).text),
                 ": on, next to, behind, in front of, between, away from, left or right of "
                 "something, or down"}));
  }
  const std::size_t start = pos_;
  pos_ += put->length;
  action.put = put->relation;
  action.destination.push_back(ParseObject(Said(start), Single()));
  if (action.put == PutRelation::kBetween) {
    if (!Accept("and")) {
      Fail(Concat({"I expected 'and' and a second object after ", Quoted(Said(start))}));
    }
    action.destination.push_back(ParseObject("and", Single()));
  }
}

// --- Questions.

bool Parser::AcceptBe() {
  if (AcceptAny({"was", "were"})) {
    tense_ = TimeKind::kPast;
    return true;
  }
  return AcceptAny({"is", "are"});
}

int Parser::ParseSubject(std::string_view after, Determiner bare) {
  NounOptions options;
  options.bare = bare;
  in_question_subject_ = true;
  const int subject = ParseObject(after, options);
  in_question_subject_ = false;
  antecedent_ = subject;
  return subject;
}

void Parser::ParseQuestion() {
  const std::size_t start = pos_;
  Question question;
  if (Accept("where")) {
    if (Accept("will")) {
      question.kind = QuestionKind::kWhereWillBe;
      question.subject = ParseSubject("where will");
      if (!Accept("be")) FailHere();
      const std::optional<TimeRef> time = TryParseTime();
      if (!time || time->kind != TimeKind::kFuture) {
        Fail("I expected how far ahead after 'be', such as 'in 2 seconds'");
      }
      question.time = *time;
      utterance_.question = question;
      return;
    }
    if (!AcceptBe()) FailHere();
    question.kind = QuestionKind::kWhere;
    question.subject = ParseSubject(Said(start));
  } else if (Accept("what")) {
    ParseWhat(question, start);
  } else if (Accept("which")) {
    ParseWhich(question, start);
  } else if (Accept("how")) {
    ParseHow(question, start);
  } else if (AcceptAny({"was there", "were there", "did you see"})) {
    tense_ = TimeKind::kPast;
    ParseIsThere(question, start);
  } else if (AcceptAny({"is there", "are there", "do you see", "can you see"})) {
    ParseIsThere(question, start);
  } else if (AcceptBe()) {
    ParseIsIt(question, start);
  } else {
    FailHere();
  }
  question.time = TryParseTime().value_or(
      TimeRef{.kind = tense_, .seconds = 0.0, .event = {}, .event_object = -1});
  if (question.time.kind != TimeKind::kNow) {
    for (const auto& [description, clause] : untensed_) {
      Desc(description).spatial[clause].time = question.time;
    }
  }
  utterance_.question = question;
}

void Parser::ParseIsThere(Question& question, std::size_t start) {
  question.kind = QuestionKind::kIsThere;
  question.subject = ParseSubject(Said(start), Determiner::kA);
}

void Parser::ParseWhat(Question& question, std::size_t start) {
  if (AcceptAny({"colour", "color", "shape"})) {
    question.kind =
        tokens_[pos_ - 1].text == "shape" ? QuestionKind::kWhatShape : QuestionKind::kWhatColour;
    if (!AcceptBe()) FailHere();
    question.subject = ParseSubject(Said(start));
  } else if (AcceptAny({"did", "does", "do"})) {
    if (tokens_[pos_ - 1].text == "did") tense_ = TimeKind::kPast;
    if (Accept("i")) {
      if (!AcceptAny({"move", "push"})) FailHere();
      question.kind = QuestionKind::kWhatMoved;
    } else if (Accept("you")) {
      if (AcceptAny({"touch", "tap"})) {
        question.kind = QuestionKind::kWhatTouched;
      } else if (Accept("weigh")) {
        question.kind = QuestionKind::kWhatWeighed;
      } else if (AcceptAny({"put down", "drop", "release", "let go of"})) {
        question.kind = QuestionKind::kWhatReleased;
      } else if (AcceptAny({"hold", "pick up", "grab", "lift", "carry"})) {
        question.kind = QuestionKind::kWhatHolding;
      } else {
        FailHere();
      }
    } else {
      question.kind = QuestionKind::kHowHeavy;
      question.subject = ParseSubject(Said(start));
      if (!Accept("weigh")) FailHere();
    }
  } else if (!AcceptBe()) {
    FailHere();
  } else if (Accept("you")) {
    if (!AcceptAny({"holding", "carrying", "grasping"})) FailHere();
    question.kind = QuestionKind::kWhatHolding;
  } else if (AcceptAny({"in your hand", "in your gripper"})) {
    question.kind = QuestionKind::kWhatHolding;
  } else if (Accept("the weight of")) {
    question.kind = QuestionKind::kHowHeavy;
    question.subject = ParseSubject(Said(start));
  } else {
    if (!MatchSpatial(Rest())) {
      Fail(Concat({"I expected a place after ", Quoted(Said(start)),
                   ", such as 'on my left' or 'near the red ball'"}));
    }
    question.kind = QuestionKind::kWhat;
    Description what;  // whatever is there: the answer lists every match
    what.determiner = Determiner::kAll;
    what.spatial.push_back(ParseSpatial());
    what.text = Said(start);
    question.subject = Add(std::move(what));
    untensed_.emplace_back(question.subject, 0);
  }
}

// "which ball is on my left", "which of the blocks was the heaviest", "which balls are red":
// the words after "is" narrow the subject, which takes every match unless they rank it.
void Parser::ParseWhich(Question& question, std::size_t start) {
  question.kind = QuestionKind::kWhich;
  Accept("of");
  question.subject = ParseSubject(Said(start), Determiner::kAll);
  if (!AcceptBe()) Fail(Concat({"I expected 'is' or 'was' after ", Quoted(Said(start))}));
  // A copy: the clauses parsed here add descriptions, which may move the subject's.
  Description subject = Desc(question.subject);
  const std::size_t predicate = pos_;
  const bool placed = ParsePredicate(subject, start);
  Desc(question.subject) = std::move(subject);
  if (placed) untensed_.emplace_back(question.subject, Desc(question.subject).spatial.size() - 1);
  question.predicate = Said(predicate);
}

// "is the blue ball on my left", "was the red block heavy", "is it the biggest": the subject
// as said, and a test: what the predicate picks out among everything the subject's words fit
// ("the blue balls on my left"), or for a ranking among the things of its kind ("the
// heaviest block").
void Parser::ParseIsIt(Question& question, std::size_t start) {
  // The subject's noun phrase would take "on my left" in "is the blue ball on my left" as its
  // own: it ends at the last word that leaves a whole predicate (and a time) after it.
  for (std::size_t end = tokens_.size() - 1; end > pos_; --end) {
    Parser trial = *this;
    Question attempt = question;
    if (trial.TryIsIt(attempt, start, end)) {
      *this = std::move(trial);
      question = std::move(attempt);
      return;
    }
  }
  ParseIsItUpTo(question, start, tokens_.size());  // no split fits: fail with this reading's reason
}

bool Parser::TryIsIt(Question& question, std::size_t start, std::size_t subject_end) {
  try {
    ParseIsItUpTo(question, start, subject_end);
  } catch (const Failure&) {
    return false;
  }
  const std::size_t here = pos_;
  TryParseTime();
  const bool whole = AtEnd();
  pos_ = here;
  return whole;
}

void Parser::ParseIsItUpTo(Question& question, std::size_t start, std::size_t subject_end) {
  question.kind = QuestionKind::kIsIt;
  std::vector<Token> all = tokens_;
  tokens_.resize(subject_end);
  question.subject = ParseSubject(Said(start));
  if (!AtEnd()) Fail(Concat({"I expected a place or a property after ", Quoted(Said(start))}));
  tokens_ = std::move(all);
  const std::size_t predicate = pos_;
  Description asked;
  asked.determiner = Determiner::kAll;
  const bool placed = ParsePredicate(asked, start);
  question.predicate = Said(predicate);

  const Description& subject = Desc(question.subject);
  const bool plain = subject.determiner != Determiner::kIt && subject.join == Description::Join::kNone;
  const bool ranked = asked.superlative || asked.ordinal;
  Description test = plain && !ranked ? subject : Description{};
  test.shape = plain ? subject.shape : Shape::kAny;
  test.determiner = asked.determiner;
  test.ordinal = asked.ordinal;
  test.superlative = asked.superlative;
  test.superlative_ref = asked.superlative_ref;
  if (asked.colour) test.colour = asked.colour;
  if (asked.size) test.size = asked.size;
  if (asked.weight) test.weight = asked.weight;
  for (SpatialClause& clause : asked.spatial) test.spatial.push_back(std::move(clause));
  test.text = Said(start);
  std::vector<std::size_t> untensed;  // the copied clauses take the question's time, as the subject's do
  for (const auto& [description, clause] : untensed_) {
    if (description == question.subject && plain && !ranked) untensed.push_back(clause);
  }
  if (placed) untensed.push_back(test.spatial.size() - 1);
  question.test = Add(std::move(test));
  for (std::size_t clause : untensed) untensed_.emplace_back(question.test, clause);
}

// What a which or yes/no question or a relative clause says of its subject: a place ("on my
// left", "left of the red ball") or properties ("red", "heavy", "the biggest", "closest to
// me"), added to `description`; true when it was a place.
bool Parser::ParsePredicate(Description& description, std::size_t start) {
  if (MatchSpatial(Rest())) {
    description.spatial.push_back(ParseSpatial());
    return true;
  }
  Accept("the");
  bool modified = false;
  while (ParsePremodifier(description)) modified = true;
  if (!modified) {
    Fail(Concat({"I expected a place or a property after ", Quoted(Said(start)),
                 ", such as 'on my left' or 'the heaviest'"}));
  }
  Accept("one");
  if (description.superlative || description.ordinal) description.determiner = Determiner::kThe;
  ParseSuperlativeReference(description);
  DefaultDistanceReference(description);
  return false;
}

void Parser::ParseHow(Question& question, std::size_t start) {
  question.kind = QuestionKind::kHowHeavy;
  if (Accept("heavy")) {
    if (!AcceptBe()) FailHere();
    question.subject = ParseSubject(Said(start));
  } else if (Accept("much")) {
    if (Accept("did")) {
      tense_ = TimeKind::kPast;
    } else if (!AcceptAny({"does", "do"})) {
      FailHere();
    }
    question.subject = ParseSubject(Said(start));
    if (!Accept("weigh")) FailHere();
  } else if (Accept("many")) {
    question.kind = QuestionKind::kHowMany;
    const std::size_t subject_start = pos_;
    question.subject = ParseSubject(Said(start));
    Desc(question.subject).determiner = Determiner::kAll;
    if (AcceptBe()) {
      Accept("there");
      if (MatchSpatial(Rest())) {
        SpatialClause clause = ParseSpatial();  // first: its references may move the subject
        Desc(question.subject).spatial.push_back(std::move(clause));
        untensed_.emplace_back(question.subject, Desc(question.subject).spatial.size() - 1);
        Desc(question.subject).text = Said(subject_start);  // "balls are on my left"
      }
    } else if (AcceptAny({"did you see", "were there"})) {
      tense_ = TimeKind::kPast;
    } else {
      AcceptAny({"do you see", "can you see"});
    }
  } else {
    FailHere();
  }
}

}  // namespace parsing

namespace {

using parsing::Concat;
using parsing::IsPunctuation;
using parsing::Quoted;

// Politeness carries no meaning for the robot: "could you please touch the red ball, thanks".
std::vector<Token> WithoutPoliteness(const std::vector<Token>& tokens) {
  std::vector<Token> kept;
  for (std::size_t i = 0; i < tokens.size();) {
    if (const std::size_t length = MatchPoliteness(std::span<const Token>(tokens).subspan(i))) {
      i += length;
      continue;
    }
    const bool repeated = IsPunctuation(tokens[i]) && (kept.empty() || IsPunctuation(kept.back()));
    if (!repeated) kept.push_back(tokens[i]);
    ++i;
  }
  while (!kept.empty() && IsPunctuation(kept.back())) kept.pop_back();
  return kept;
}

ParseError Error(std::string message) { return ParseError{.message = std::move(message)}; }

}  // namespace

std::expected<Utterance, ParseError> Parse(std::string_view text) {
  if (text.size() > kMaxUtteranceLength) {
    return std::unexpected(Error(Concat({"That is too long for me: please say it in at most ",
                                         std::to_string(kMaxUtteranceLength), " characters"})));
  }
  const std::vector<Token> tokens = Tokenize(text);
  if (tokens.empty()) {
    return std::unexpected(Error("I didn't hear anything: tell me what to do or ask me something"));
  }
  for (const Token& token : tokens) {
    if (!token.number && !IsPunctuation(token) && token.text != "=" && !IsKnownWord(token.text)) {
      return std::unexpected(Error(Concat({"I don't know the word ", Quoted(token.text)})));
    }
  }
  std::vector<Token> meaningful = WithoutPoliteness(tokens);
  if (meaningful.empty()) {
    return std::unexpected(
        Error("I only heard politeness: tell me what to do, such as 'touch the red ball', or ask "
              "me something"));
  }
  try {
    return parsing::Parser(std::move(meaningful), text).Run();
  } catch (const parsing::Failure& failure) {
    return std::unexpected(Error(failure.message));
  }
}

}  // namespace simrip::language
