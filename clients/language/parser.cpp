// SimRip — the natural-language parser (see parser.hpp): Parse itself, and the grammar's rules
// for commands (parser_grammar.hpp; questions are in parser_questions.cpp, noun phrases in
// parser_phrases.cpp).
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
  if (!ParseDeclined()) {
    if (!AtAction(0, false)) {
      Fail(AtEnd() ? std::string("I expected something to do, such as 'touch the red ball'")
                   : Concat({"I expected something to do, such as 'touch' or 'pick up', not ",
                             Quoted(Word())}));
    }
    ParseActionItem(companion);
  }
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
  if (pos_ > start && ParseDeclined()) return true;
  if (pos_ > start && AtAction(0, false)) {
    ParseActionItem(-1);
    return true;
  }
  if (then && !utterance_.actions.empty() && AtNounPhrase()) {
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

// "don't touch the red ball" ("don't" is "do not"): kept as said, for the answer, and not done.
bool Parser::ParseDeclined() {
  if (!At("do not") || !AtAction(2, false)) return false;
  pos_ += 2;
  const std::size_t start = pos_;
  ParseVerbPhrase(false);
  utterance_.declined.push_back(Said(start));
  return true;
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
                 ": on, next to, behind, in front of, between, away from, left or right of, "
                 "the other side of or under something, or down"}));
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
