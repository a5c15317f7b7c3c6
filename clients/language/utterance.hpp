// SimRip — what a parsed utterance says, before anything is grounded: the parser's output and
// the grounder's input. Words stay words here (a colour is the word "blue", not a region of
// colour space); what they pick out in the world is the grounder's business.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace simrip::language {

//! Whose left: the speaker (the user: "my", the default), the robot ("your") or the table
//! seen from above.
enum class Perspective { kSpeaker, kRobot };

//! The spatial words, as /v1/relations names them (plus away_from for put, on for put).
enum class Relation { kLeftOf, kRightOf, kInFrontOf, kBehind, kNear, kFar, kClosestTo, kBetween };

//! When a clause or a question holds.
struct TimeRef {
  enum class Kind {
    kNow,          //!< present tense, no time words
    kPast,         //!< past tense without a time: "that was on my left" (some earlier time)
    kStart,        //!< "at the start", "at the beginning"
    kAgo,          //!< "5 seconds ago": `seconds` before now
    kAt,           //!< "at 12 seconds", "at t=12": `seconds` since the episode start
    kBeforeEvent,  //!< "before you touched it": just before the robot's act on `event_object`
    kAfterEvent,   //!< "after you touched it"
    kFuture,       //!< "in 2 seconds" (where will X be): `seconds` after now
  };
  Kind kind = Kind::kNow;
  double seconds = 0.0;
  //! kBeforeEvent/kAfterEvent: the robot's act named ("touched", "grasped", "weighed",
  //! "released") or the user's ("user_moved").
  std::string event;
  //! kBeforeEvent/kAfterEvent: index into Utterance::descriptions of the object acted on; -1
  //! for "it" left to the context.
  int event_object = -1;
};

//! "on my left", "left of the red ball", "between the ball and the block", "near you".
struct SpatialClause {
  Relation relation = Relation::kLeftOf;
  Perspective viewer = Perspective::kSpeaker;
  //! The reference objects as indexes into Utterance::descriptions: none for the viewer's own
  //! body ("on my left", "near me", "closest to you"), one, or two for between (one when the
  //! other end is a body: "between me and the red block").
  std::vector<int> refs;
  //! "near me" / "closest to you" / "between you and X": the body named, which may differ from
  //! the viewer.
  std::optional<Perspective> body;
  TimeRef time;  //!< "that is" (kNow), "that was" (kPast), "at the start", ...
};

//! What happened to an object: "that you were holding", "that I moved", "that you touched",
//! "that you put down".
struct HistoryClause {
  enum class Kind { kHeldByRobot, kMovedByUser, kTouchedByRobot, kWeighedByRobot, kReleasedByRobot };
  Kind kind = Kind::kHeldByRobot;
  TimeRef time;  //!< kPast unless the clause names a time
};

//! "the biggest", "the leftmost", "the heaviest", "the one closest to me".
enum class Superlative { kBiggest, kSmallest, kLeftmost, kRightmost, kNearest, kFarthest, kHeaviest, kLightest };

//! A referring expression: "the heavy blue block that was on my left", "all the balls except
//! the red one", "it", "the second ball".
struct Description {
  enum class Determiner {
    kThe,  //!< one definite referent: "the", "that", possessive-free singular
    kA,    //!< any one: "a", "an", "some", "any"
    kAll,  //!< every match: "all the", "every", "each", "both", plural nouns
    kIt,   //!< a pronoun: "it", "that one", "them" — the context's referent
  };
  Determiner determiner = Determiner::kThe;
  std::optional<std::string> colour;  //!< the colour word as said: "blue"
  enum class Size { kSmall, kLarge };
  std::optional<Size> size;
  enum class Shape { kAny, kBall, kBlock };  //!< ball/circle/sphere; block/square/cube/box; one/thing/object
  Shape shape = Shape::kAny;
  enum class Weight { kHeavy, kLight };
  std::optional<Weight> weight;
  std::optional<int> ordinal;  //!< "the second ball": 2, counted left to right from the speaker
  //! "two balls" (any two: kA), "the three blocks" (just so many fit: kThe); from 2 up.
  std::optional<int> count;
  std::optional<Superlative> superlative;
  //! For kNearest/kFarthest: the reference ("closest to me": empty refs with body kSpeaker).
  std::optional<SpatialClause> superlative_ref;
  std::vector<SpatialClause> spatial;
  std::vector<HistoryClause> history;
  std::vector<int> except;  //!< "except the red one": indexes into Utterance::descriptions
  //! "the red ball or the green ball": the alternatives (indexes), the first that exists
  //! wins; "the red ball and the blue block": all of them. Empty for a plain description.
  enum class Join { kNone, kAnd, kOr };
  Join join = Join::kNone;
  std::vector<int> parts;
  std::string text;  //!< the words it came from, for answers ("the heavy blue block")
};

enum class Manner { kNormal, kSlowly, kQuickly };

//! Where put sets the object down, relative to the destination objects.
//! Where put sets the object: /v1/commands' placements (docs/PLACEMENT.md), and under, which
//! the planner composes of them.
enum class PutRelation { kOn, kNextTo, kBehind, kInFrontOf, kBetween, kAwayFrom, kLeftOf, kRightOf, kOtherSideOf, kUnder };

//! One thing the robot is told to do.
struct Action {
  enum class Verb { kTouch, kPickUp, kLift, kPut, kWeigh, kLookAt, kPointAt, kGiveMe, kDrop };
  Verb verb = Verb::kTouch;
  int object = -1;  //!< index into Utterance::descriptions; -1 for none ("drop", "put it down" uses kIt)
  int instrument = -1;  //!< "touch X with Y": Y
  PutRelation put = PutRelation::kNextTo;
  std::vector<int> destination;  //!< put: one object, two for between; empty for "put it down"
  Manner manner = Manner::kNormal;
};

//! "if there is a green ball, ...": holds when the description has a referent.
struct Condition {
  int description = -1;
  bool negated = false;  //!< "if there is no green ball"
};

//! A question, answered from memory (and, for the future, from simulation).
struct Question {
  enum class Kind {
    kWhere,        //!< where is/was X [time]
    kWhat,         //!< what is on my left / what was near the red ball [time]: `subject` describes
    kWhatColour,   //!< what colour is X
    kWhatShape,    //!< what shape is X
    kHowHeavy,     //!< how heavy is X / what does X weigh (weighs it when unknown)
    kHowMany,      //!< how many X are there [time]
    kWhatHolding,  //!< what are/were you holding [time]
    kIsThere,      //!< is there an X [time]
    kIsIt,         //!< is the blue ball on my left / was it heavy: `test` holds the predicate
    kWhatMoved,    //!< what did I move [time]
    kWhatTouched,  //!< what did you touch [time]
    kWhatWeighed,  //!< what did you weigh [time]
    kWhatReleased,  //!< what did you put down / drop [time]
    kWhich,        //!< which ball is on my left / which block is the heaviest: `predicate` says
    kWhereWillBe,  //!< where will X be in N seconds
  };
  Kind kind = Kind::kWhere;
  int subject = -1;  //!< the description asked about; kWhat: a description of "what" with the clause
  TimeRef time;
  //! kWhich, kIsIt: the words after "is" as said ("on my left", "the heaviest"), folded into
  //! `subject` (kWhich) or `test` (kIsIt); kept for the answer.
  std::string predicate;
  //! kIsIt: every object the subject's words fit, narrowed by the predicate; the answer is yes
  //! when it holds the subject's referent.
  int test = -1;
};

//! A whole utterance: either a question or commands (possibly under a condition), with every
//! description it mentions in one table that the other parts index into.
struct Utterance {
  std::vector<Description> descriptions;
  std::optional<Question> question;
  std::optional<Condition> condition;
  std::vector<Action> actions;  //!< in the order to carry them out ("before A, do B" gives A after B)
  //! "no — the blue one", "I mean the blue one": the parser already applied the correction;
  //! kept so the answer can acknowledge it.
  bool corrected = false;
  //! "don't touch the red ball": the verb phrases declined, as said; parsed, never done.
  std::vector<std::string> declined;
  std::string text;  //!< the utterance as typed
};

}  // namespace simrip::language
