// SimRip — the parser's vocabulary: which words name colours, sizes, shapes, weights, orders,
// verbs, events, places and manners, and the fixed phrases (politeness, correction markers)
// the grammar recognises. Phrases are matched at the start of a token span.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "clients/language/tokenizer.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

//! How many tokens at the start of `tokens` spell `phrase` ("pick up"): its word count, or 0.
std::size_t MatchPhrase(std::span<const Token> tokens, std::string_view phrase);

//! A colour word, kept as said; whether the table holds that colour is the grounder's call.
bool IsColourWord(std::string_view word);
//! small/little/tiny, large/big/huge.
std::optional<Description::Size> SizeWord(std::string_view word);
//! heavy/heavier, light/lighter.
std::optional<Description::Weight> WeightWord(std::string_view word);
//! first..tenth, 1st..10th.
std::optional<int> OrdinalWord(std::string_view word);
//! biggest, leftmost, closest, heaviest, ...
std::optional<Superlative> SuperlativeWord(std::string_view word);
//! slowly/gently/carefully, quickly/fast.
std::optional<Manner> MannerWord(std::string_view word);

//! A noun naming a shape: "balls" is kBall and plural; "one" stands for a noun said before.
struct NounWord {
  Description::Shape shape = Description::Shape::kAny;
  bool plural = false;
  bool anaphoric = false;  //!< "one", "ones": the shape comes from the context
};
std::optional<NounWord> ShapeNoun(std::string_view word);

//! A verb (or verb phrase: "pick up", "let go of") at the start of `tokens`.
struct VerbMatch {
  Action::Verb verb = Action::Verb::kTouch;
  std::size_t length = 0;     //!< tokens it spans
  std::string_view particle;  //!< expected after the object: "pick it up", "give it to me"
};
//! The longest verb at the start of `tokens`, in the base form or (`gerund`) the -ing form.
std::optional<VerbMatch> MatchVerb(std::span<const Token> tokens, bool gerund);

//! A past act after "you"/"I" ("touched", "picked up", "were holding", "moved").
struct EventMatch {
  std::string_view event;  //!< TimeRef::event: touched, grasped, weighed, released, user_moved
  std::size_t length = 0;
  std::string_view particle;  //!< "you picked it up"
  bool present = false;       //!< "you are holding": holds now, not in the past
};
//! The longest act at the start of `tokens` that the user (`by_user`) or the robot does.
std::optional<EventMatch> MatchEvent(std::span<const Token> tokens, bool by_user);

//! A spatial phrase opening a clause: "on my left", "to the left of", "between", "near".
struct SpatialPhrase {
  Relation relation = Relation::kLeftOf;
  std::size_t length = 0;
  std::optional<Perspective> viewer;  //!< "my left" / "your left"
  enum class Reference { kViewerSide, kObject, kTwoObjects };
  Reference reference = Reference::kObject;  //!< what follows: nothing, X (or me/you), X and Y
};
std::optional<SpatialPhrase> MatchSpatial(std::span<const Token> tokens);

//! Where put sets an object down: "on", "on top of", "next to", "between", "away from", ...
struct PutPhrase {
  PutRelation relation = PutRelation::kNextTo;
  std::size_t length = 0;
};
std::optional<PutPhrase> MatchPutRelation(std::span<const Token> tokens);

//! "from your view", "from where I am": whose left a clause means.
struct ViewpointPhrase {
  Perspective viewer = Perspective::kSpeaker;
  std::size_t length = 0;
};
std::optional<ViewpointPhrase> MatchViewpoint(std::span<const Token> tokens);

//! Tokens of a politeness phrase at the start ("please", "could you", "I want you to"), or 0.
std::size_t MatchPoliteness(std::span<const Token> tokens);
//! Tokens of a self-correction marker at the start ("no", "sorry", "I mean"), or 0.
std::size_t MatchCorrectionMarker(std::span<const Token> tokens);
//! Seconds per unit for "second(s)", "sec", "s", "minute(s)", or nothing.
std::optional<double> TimeUnit(std::string_view word);

//! Whether the grammar has any use for `word` (numbers and punctuation aside).
bool IsKnownWord(std::string_view word);

}  // namespace simrip::language
