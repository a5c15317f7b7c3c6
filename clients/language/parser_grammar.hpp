// SimRip — the parser's grammar, shared by parser.cpp (commands, questions, Parse itself) and
// parser_phrases.cpp (noun phrases, clauses, time): one recursive-descent rule per phrase type.
// A rule that cannot go on throws a Failure naming the word it stopped at; Parse turns that
// into a ParseError, so the rules read like the grammar. Internal to the parser.
#pragma once

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clients/language/lexicon.hpp"
#include "clients/language/tokenizer.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language::parsing {

using Determiner = Description::Determiner;
using Shape = Description::Shape;
using TimeKind = TimeRef::Kind;
using QuestionKind = Question::Kind;

//! Why a rule stopped: the sentence Parse returns as the ParseError.
struct Failure {
  std::string message;
};

//! The parts end to end (appending, which GCC's -Wrestrict accepts where "a" + s is flagged).
inline std::string Concat(std::initializer_list<std::string_view> parts) {
  std::string joined;
  for (std::string_view part : parts) joined += part;
  return joined;
}

//! 'words', as messages quote what the person said.
inline std::string Quoted(std::string_view words) { return Concat({"'", words, "'"}); }

inline bool IsPunctuation(const Token& token) {
  return token.text == kComma || token.text == kDash;
}

//! How a noun phrase is read where it stands.
struct NounOptions {
  bool single = false;                 //!< a clause's reference: no "and"/"or", no "except"
  bool leaves_destination = false;     //!< put's object: "next to X" says where to put it
  std::optional<Shape> one_shape;      //!< what "one" stands for here ("no, the blue one")
  Determiner bare = Determiner::kThe;  //!< without a determiner ("there is no green ball": kA)
};

//! The most a count may say: the number words go up to "twenty".
inline constexpr int kMaxCount = 20;

inline NounOptions Single() {
  NounOptions options;
  options.single = true;
  return options;
}

//! One utterance's parse: the tokens (politeness already removed) and the Utterance so far.
class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string_view text) : tokens_(std::move(tokens)) {
    utterance_.text = text;
  }
  //! The whole utterance: a question or commands; throws Failure.
  Utterance Run();

 private:
  // --- Tokens.
  std::span<const Token> Rest(std::size_t ahead = 0) const {
    return std::span<const Token>(tokens_).subspan(std::min(pos_ + ahead, tokens_.size()));
  }
  bool AtEnd() const { return pos_ >= tokens_.size(); }
  std::string_view Word(std::size_t ahead = 0) const {
    return pos_ + ahead < tokens_.size() ? std::string_view(tokens_[pos_ + ahead].text) : "";
  }
  bool At(std::string_view phrase, std::size_t ahead = 0) const {
    return MatchPhrase(Rest(ahead), phrase) > 0;
  }
  bool AtAny(std::initializer_list<std::string_view> phrases) const {
    return std::any_of(phrases.begin(), phrases.end(), [&](auto phrase) { return At(phrase); });
  }
  bool Accept(std::string_view phrase) {
    const std::size_t length = MatchPhrase(Rest(), phrase);
    pos_ += length;
    return length > 0;
  }
  bool AcceptAny(std::initializer_list<std::string_view> phrases) {
    return std::any_of(phrases.begin(), phrases.end(), [&](auto phrase) { return Accept(phrase); });
  }
  // The words from `start` up to here: a description's text, and the context in messages.
  std::string Said(std::size_t start) const {
    std::string said;
    for (std::size_t i = start; i < pos_ && i < tokens_.size(); ++i) {
      if (!said.empty() && tokens_[i].text != kComma) said += ' ';
      said += tokens_[i].text;
    }
    return said;
  }
  [[noreturn]] void Fail(std::string message) const { throw Failure{std::move(message)}; }
  [[noreturn]] void FailHere() const {
    if (AtEnd()) Fail(Concat({"I expected more after ", Quoted(Said(pos_ < 3 ? 0 : pos_ - 3))}));
    std::string message = Concat({"I didn't understand ", Quoted(Word())});
    if (pos_ > 0) message += Concat({" after ", Quoted(Said(pos_ < 3 ? 0 : pos_ - 3))});
    Fail(std::move(message));
  }
  [[noreturn]] void FailExpectedObject(std::string_view after) const {
    std::string message = Concat({"I expected an object after ", Quoted(after)});
    if (!AtEnd()) message += Concat({", not ", Quoted(Word())});
    Fail(std::move(message));
  }

  // --- Descriptions.
  Description& Desc(int index) {
    return utterance_.descriptions.at(static_cast<std::size_t>(index));
  }
  int Add(Description description) {
    utterance_.descriptions.push_back(std::move(description));
    return static_cast<int>(utterance_.descriptions.size()) - 1;
  }
  std::size_t PronounLength() const;
  // "two balls": the count a number before a description word gives (2 to kMaxCount).
  std::optional<int> CountHere() const;
  bool AtNounPhrase() const;
  // A noun phrase with its "and"/"or" alternatives and "except" exclusions.
  int ParseObject(std::string_view after, const NounOptions& options = {});
  // "the red block, the green ball and the blue ball": the items after commas, kept only when
  // an "and" or "or" ends the list.
  void ParseCommaItems(std::vector<int>& parts, NounOptions& part);
  // "and" joins objects unless a new command follows ("touch X and pick up Y", "and then",
  // "and don't drop it").
  bool AtConjunction(std::string_view connector) const;
  void ParseExcept(int head);
  std::optional<int> TryParseSingle(const NounOptions& options);
  bool ParseDeterminer(Description& description);
  bool ParsePremodifier(Description& description);
  // Clauses after the noun; `untensed` collects the reduced ones, which take a question's time.
  void ParsePostmodifiers(Description& description, const NounOptions& options,
                          std::vector<std::size_t>& untensed);
  // "the one closest to me", "the ball farthest from the red block", "the closest ball to you".
  bool ParseSuperlativeReference(Description& description);
  // "the closest ball" with no reference named: closest to the speaker.
  void DefaultDistanceReference(Description& description);
  // "that is on my left", "which was left of the red ball at the start", "that you touched",
  // "that is not red".
  bool ParseRelativeClause(Description& description);
  // "(that) you were holding", "(that) I moved", "you touched 5 seconds ago".
  bool ParseHistory(Description& description);
  // A clause MatchSpatial found here: "on my left", "left of X", "behind you", "between X and Y".
  SpatialClause ParseSpatial();
  // The reference of a relation: the speaker's or the robot's body, or an object.
  void ParseReference(SpatialClause& clause, std::string_view after);

  // --- Time.
  std::optional<TimeRef> TryParseTime();
  // "before you touched it", "after you picked up the red ball", "before I moved it".
  TimeRef ParseEventTime();

  // --- Commands.
  bool AtAction(std::size_t ahead, bool gerund) const;
  void ParseManner(Action& action);
  void ParseCommands();
  // "if there is (no) green ball, ..." or, after the commands, "... if there is one".
  void ParseCondition(bool trailing);
  // "instead of X" / "instead of touching X": parsed, kept in the table, not done.
  void ParseReplaced();
  void ParseActionItem(int companion);
  int JoinAnd(int first, int second);
  // The next command after ",", "and", "then": a verb phrase, a correction, or (after "then")
  // a new object for the same verb ("touch X and then Y").
  bool ParseNextItem();
  // "don't touch the red ball": kept as said, for the answer, and not done.
  bool ParseDeclined();
  // "— no — the blue one", ", I mean the blue one", "no, wait, weigh it instead": a noun phrase
  // replaces the last action's object ("one" keeping its shape), a verb phrase the action.
  bool ParseCorrection();
  Action ParseVerbPhrase(bool gerund);
  // put X on/next to/between Y (and Z)/..., put X down, put down X.
  void ParsePut(Action& action, const std::string& verb);

  // --- Questions.
  bool AcceptBe();
  int ParseSubject(std::string_view after, Determiner bare = Determiner::kThe);
  void ParseQuestion();
  void ParseWhat(Question& question, std::size_t start);
  void ParseWhich(Question& question, std::size_t start);
  void ParseIsThere(Question& question, std::size_t start);
  void ParseIsIt(Question& question, std::size_t start);
  // One reading of a yes/no question: the subject in the words before `subject_end`, the
  // predicate after; TryIsIt: false when it fails or leaves more than a time after it.
  bool TryIsIt(Question& question, std::size_t start, std::size_t subject_end);
  void ParseIsItUpTo(Question& question, std::size_t start, std::size_t subject_end);
  // What a which or yes/no question or a relative clause says of its subject, added to
  // `description`; true when it was a place.
  bool ParsePredicate(Description& description, std::size_t start);
  void ParseHow(Question& question, std::size_t start);

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  Utterance utterance_;
  int antecedent_ =
      -1;  // what "it" refers to: the last object acted on, asked about or conditioned on
  std::optional<Shape> last_shape_;  // what "one" stands for when the context names no shape
  bool in_question_subject_ =
      false;                         // time words after a question's subject belong to the question
  TimeKind tense_ = TimeKind::kNow;  // the question's tense: "was", "were", "did" → kPast
  std::vector<std::pair<int, std::size_t>> untensed_;  // (description, clause) of reduced clauses
};

}  // namespace simrip::language::parsing
