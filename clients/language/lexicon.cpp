// SimRip — the parser's vocabulary tables (see lexicon.hpp). Every phrase lives in one table
// here, so IsKnownWord can tell a word the grammar never uses from one misplaced.
#include "clients/language/lexicon.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <unordered_set>

namespace simrip::language {
namespace {

using Shape = Description::Shape;
using Verb = Action::Verb;
using Reference = SpatialPhrase::Reference;

template <typename Entry>
struct Phrase {
  std::string_view words;
  Entry entry;
};

// The entry whose phrase is the longest one at the start of `tokens`.
template <typename Entry, std::size_t N>
std::optional<std::pair<Entry, std::size_t>> Longest(const std::array<Phrase<Entry>, N>& table,
                                                     std::span<const Token> tokens) {
  std::optional<std::pair<Entry, std::size_t>> best;
  for (const Phrase<Entry>& phrase : table) {
    const std::size_t length = MatchPhrase(tokens, phrase.words);
    if (length > 0 && (!best || length > best->second)) best.emplace(phrase.entry, length);
  }
  return best;
}

template <typename Entry, std::size_t N>
std::optional<Entry> Word(const std::array<Phrase<Entry>, N>& table, std::string_view word) {
  for (const Phrase<Entry>& phrase : table) {
    if (phrase.words == word) return phrase.entry;
  }
  return std::nullopt;
}

constexpr std::array<std::string_view, 19> kColours = {
    "red",  "green", "blue", "yellow",  "purple", "orange", "black",  "white", "pink",     "brown",
    "grey", "gray",  "cyan", "magenta", "violet", "gold",   "silver", "beige", "turquoise"};

constexpr std::array<Phrase<Description::Size>, 6> kSizes = {{{"small", Description::Size::kSmall},
                                                              {"little", Description::Size::kSmall},
                                                              {"tiny", Description::Size::kSmall},
                                                              {"large", Description::Size::kLarge},
                                                              {"big", Description::Size::kLarge},
                                                              {"huge", Description::Size::kLarge}}};

constexpr std::array<Phrase<Description::Weight>, 4> kWeights = {
    {{"heavy", Description::Weight::kHeavy},
     {"heavier", Description::Weight::kHeavy},
     {"light", Description::Weight::kLight},
     {"lighter", Description::Weight::kLight}}};

constexpr std::array<Phrase<int>, 20> kOrdinals = {
    {{"first", 1}, {"second", 2},  {"third", 3},  {"fourth", 4}, {"fifth", 5},
     {"sixth", 6}, {"seventh", 7}, {"eighth", 8}, {"ninth", 9},  {"tenth", 10},
     {"1st", 1},   {"2nd", 2},     {"3rd", 3},    {"4th", 4},    {"5th", 5},
     {"6th", 6},   {"7th", 7},     {"8th", 8},    {"9th", 9},    {"10th", 10}}};

constexpr std::array<Phrase<Superlative>, 14> kSuperlatives = {
    {{"biggest", Superlative::kBiggest},
     {"largest", Superlative::kBiggest},
     {"smallest", Superlative::kSmallest},
     {"tiniest", Superlative::kSmallest},
     {"leftmost", Superlative::kLeftmost},
     {"left-most", Superlative::kLeftmost},
     {"rightmost", Superlative::kRightmost},
     {"right-most", Superlative::kRightmost},
     {"closest", Superlative::kNearest},
     {"nearest", Superlative::kNearest},
     {"farthest", Superlative::kFarthest},
     {"furthest", Superlative::kFarthest},
     {"heaviest", Superlative::kHeaviest},
     {"lightest", Superlative::kLightest}}};

constexpr std::array<Phrase<Manner>, 9> kManners = {{{"slowly", Manner::kSlowly},
                                                     {"slow", Manner::kSlowly},
                                                     {"gently", Manner::kSlowly},
                                                     {"carefully", Manner::kSlowly},
                                                     {"quickly", Manner::kQuickly},
                                                     {"fast", Manner::kQuickly},
                                                     {"rapidly", Manner::kQuickly},
                                                     {"swiftly", Manner::kQuickly},
                                                     {"quick", Manner::kQuickly}}};

constexpr std::array<Phrase<NounWord>, 22> kNouns = {{
    {"ball", {Shape::kBall, false, false}},    {"balls", {Shape::kBall, true, false}},
    {"circle", {Shape::kBall, false, false}},  {"circles", {Shape::kBall, true, false}},
    {"sphere", {Shape::kBall, false, false}},  {"spheres", {Shape::kBall, true, false}},
    {"block", {Shape::kBlock, false, false}},  {"blocks", {Shape::kBlock, true, false}},
    {"square", {Shape::kBlock, false, false}}, {"squares", {Shape::kBlock, true, false}},
    {"cube", {Shape::kBlock, false, false}},   {"cubes", {Shape::kBlock, true, false}},
    {"box", {Shape::kBlock, false, false}},    {"boxes", {Shape::kBlock, true, false}},
    {"one", {Shape::kAny, false, true}},       {"ones", {Shape::kAny, true, true}},
    {"thing", {Shape::kAny, false, false}},    {"things", {Shape::kAny, true, false}},
    {"object", {Shape::kAny, false, false}},   {"objects", {Shape::kAny, true, false}},
    {"item", {Shape::kAny, false, false}},     {"items", {Shape::kAny, true, false}},
}};

struct VerbEntry {
  Verb verb;
  bool gerund;
  std::string_view particle;
};
constexpr std::array<Phrase<VerbEntry>, 56> kVerbs = {{
    {"touch", {Verb::kTouch, false, ""}},      {"touching", {Verb::kTouch, true, ""}},
    {"tap", {Verb::kTouch, false, ""}},        {"tapping", {Verb::kTouch, true, ""}},
    {"poke", {Verb::kTouch, false, ""}},       {"poking", {Verb::kTouch, true, ""}},
    {"pick up", {Verb::kPickUp, false, ""}},   {"picking up", {Verb::kPickUp, true, ""}},
    {"pick", {Verb::kPickUp, false, "up"}},    {"picking", {Verb::kPickUp, true, "up"}},
    {"grab", {Verb::kPickUp, false, ""}},      {"grabbing", {Verb::kPickUp, true, ""}},
    {"take", {Verb::kPickUp, false, ""}},      {"taking", {Verb::kPickUp, true, ""}},
    {"grasp", {Verb::kPickUp, false, ""}},     {"grasping", {Verb::kPickUp, true, ""}},
    {"lift", {Verb::kLift, false, ""}},        {"lifting", {Verb::kLift, true, ""}},
    {"raise", {Verb::kLift, false, ""}},       {"raising", {Verb::kLift, true, ""}},
    {"put", {Verb::kPut, false, ""}},          {"putting", {Verb::kPut, true, ""}},
    {"place", {Verb::kPut, false, ""}},        {"placing", {Verb::kPut, true, ""}},
    {"set", {Verb::kPut, false, ""}},          {"setting", {Verb::kPut, true, ""}},
    {"move", {Verb::kPut, false, ""}},         {"moving", {Verb::kPut, true, ""}},
    {"weigh", {Verb::kWeigh, false, ""}},      {"weighing", {Verb::kWeigh, true, ""}},
    {"look at", {Verb::kLookAt, false, ""}},   {"looking at", {Verb::kLookAt, true, ""}},
    {"point at", {Verb::kPointAt, false, ""}}, {"pointing at", {Verb::kPointAt, true, ""}},
    {"point to", {Verb::kPointAt, false, ""}}, {"pointing to", {Verb::kPointAt, true, ""}},
    {"give me", {Verb::kGiveMe, false, ""}},   {"giving me", {Verb::kGiveMe, true, ""}},
    {"hand me", {Verb::kGiveMe, false, ""}},   {"handing me", {Verb::kGiveMe, true, ""}},
    {"bring me", {Verb::kGiveMe, false, ""}},  {"bringing me", {Verb::kGiveMe, true, ""}},
    {"give", {Verb::kGiveMe, false, "to me"}}, {"giving", {Verb::kGiveMe, true, "to me"}},
    {"hand", {Verb::kGiveMe, false, "to me"}}, {"bring", {Verb::kGiveMe, false, "to me"}},
    {"drop", {Verb::kDrop, false, ""}},        {"dropping", {Verb::kDrop, true, ""}},
    {"release", {Verb::kDrop, false, ""}},     {"releasing", {Verb::kDrop, true, ""}},
    {"let go of", {Verb::kDrop, false, ""}},   {"letting go of", {Verb::kDrop, true, ""}},
}};

struct EventEntry {
  std::string_view event;
  bool by_user;
  std::string_view particle;
  bool present;
};
constexpr std::array<Phrase<EventEntry>, 23> kEvents = {{
    {"touched", {"touched", false, "", false}},      {"tapped", {"touched", false, "", false}},
    {"poked", {"touched", false, "", false}},        {"picked up", {"grasped", false, "", false}},
    {"picked", {"grasped", false, "up", false}},     {"grabbed", {"grasped", false, "", false}},
    {"took", {"grasped", false, "", false}},         {"grasped", {"grasped", false, "", false}},
    {"lifted", {"grasped", false, "", false}},       {"held", {"grasped", false, "", false}},
    {"were holding", {"grasped", false, "", false}}, {"was holding", {"grasped", false, "", false}},
    {"are holding", {"grasped", false, "", true}},   {"hold", {"grasped", false, "", true}},
    {"weighed", {"weighed", false, "", false}},      {"released", {"released", false, "", false}},
    {"dropped", {"released", false, "", false}},     {"let go of", {"released", false, "", false}},
    {"put down", {"released", false, "", false}},    {"moved", {"user_moved", true, "", false}},
    {"pushed", {"user_moved", true, "", false}},     {"picked up", {"user_moved", true, "", false}},
    {"put", {"user_moved", true, "", false}},
}};

using Side = std::optional<Perspective>;
constexpr std::array<Phrase<SpatialPhrase>, 29> kSpatial = {{
    {"on my left", {Relation::kLeftOf, 0, Perspective::kSpeaker, Reference::kViewerSide}},
    {"to my left", {Relation::kLeftOf, 0, Perspective::kSpeaker, Reference::kViewerSide}},
    {"on your left", {Relation::kLeftOf, 0, Perspective::kRobot, Reference::kViewerSide}},
    {"to your left", {Relation::kLeftOf, 0, Perspective::kRobot, Reference::kViewerSide}},
    {"on the left", {Relation::kLeftOf, 0, Side{}, Reference::kViewerSide}},
    {"on my right", {Relation::kRightOf, 0, Perspective::kSpeaker, Reference::kViewerSide}},
    {"to my right", {Relation::kRightOf, 0, Perspective::kSpeaker, Reference::kViewerSide}},
    {"on your right", {Relation::kRightOf, 0, Perspective::kRobot, Reference::kViewerSide}},
    {"to your right", {Relation::kRightOf, 0, Perspective::kRobot, Reference::kViewerSide}},
    {"on the right", {Relation::kRightOf, 0, Side{}, Reference::kViewerSide}},
    {"to the left of", {Relation::kLeftOf, 0, Side{}, Reference::kObject}},
    {"on the left of", {Relation::kLeftOf, 0, Side{}, Reference::kObject}},
    {"left of", {Relation::kLeftOf, 0, Side{}, Reference::kObject}},
    {"to the right of", {Relation::kRightOf, 0, Side{}, Reference::kObject}},
    {"on the right of", {Relation::kRightOf, 0, Side{}, Reference::kObject}},
    {"right of", {Relation::kRightOf, 0, Side{}, Reference::kObject}},
    {"in front of", {Relation::kInFrontOf, 0, Side{}, Reference::kObject}},
    {"behind", {Relation::kBehind, 0, Side{}, Reference::kObject}},
    {"near", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"near to", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"next to", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"close to", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"beside", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"by", {Relation::kNear, 0, Side{}, Reference::kObject}},
    {"far from", {Relation::kFar, 0, Side{}, Reference::kObject}},
    {"far away from", {Relation::kFar, 0, Side{}, Reference::kObject}},
    {"away from", {Relation::kFar, 0, Side{}, Reference::kObject}},
    {"between", {Relation::kBetween, 0, Side{}, Reference::kTwoObjects}},
    {"in between", {Relation::kBetween, 0, Side{}, Reference::kTwoObjects}},
}};

constexpr std::array<Phrase<PutRelation>, 27> kPutRelations = {{
    {"on", PutRelation::kOn},
    {"onto", PutRelation::kOn},
    {"on top of", PutRelation::kOn},
    {"next to", PutRelation::kNextTo},
    {"beside", PutRelation::kNextTo},
    {"near", PutRelation::kNextTo},
    {"by", PutRelation::kNextTo},
    {"close to", PutRelation::kNextTo},
    {"to", PutRelation::kNextTo},
    {"behind", PutRelation::kBehind},
    {"in front of", PutRelation::kInFrontOf},
    {"between", PutRelation::kBetween},
    {"away from", PutRelation::kAwayFrom},
    {"far from", PutRelation::kAwayFrom},
    {"to the left of", PutRelation::kLeftOf},
    {"on the left of", PutRelation::kLeftOf},
    {"left of", PutRelation::kLeftOf},
    {"to the right of", PutRelation::kRightOf},
    {"on the right of", PutRelation::kRightOf},
    {"right of", PutRelation::kRightOf},
    {"on the other side of", PutRelation::kOtherSideOf},
    {"to the other side of", PutRelation::kOtherSideOf},
    {"the other side of", PutRelation::kOtherSideOf},
    {"under", PutRelation::kUnder},
    {"underneath", PutRelation::kUnder},
    {"beneath", PutRelation::kUnder},
    {"below", PutRelation::kUnder},
}};

constexpr std::array<Phrase<Perspective>, 16> kViewpoints = {{
    {"from your view", Perspective::kRobot},
    {"from your side", Perspective::kRobot},
    {"from your perspective", Perspective::kRobot},
    {"from your point of view", Perspective::kRobot},
    {"from where you are", Perspective::kRobot},
    {"from where you stand", Perspective::kRobot},
    {"as you see it", Perspective::kRobot},
    {"from your viewpoint", Perspective::kRobot},
    {"from my view", Perspective::kSpeaker},
    {"from my side", Perspective::kSpeaker},
    {"from my perspective", Perspective::kSpeaker},
    {"from my point of view", Perspective::kSpeaker},
    {"from where i am", Perspective::kSpeaker},
    {"from where i stand", Perspective::kSpeaker},
    {"as i see it", Perspective::kSpeaker},
    {"from my viewpoint", Perspective::kSpeaker},
}};

constexpr std::array<std::string_view, 20> kPoliteness = {
    "please",       "hey",     "hi",        "hello",    "robot",         "ok",
    "okay",         "thanks",  "thank you", "just",     "kindly",        "now",
    "could you",    "can you", "would you", "will you", "i want you to", "i would like you to",
    "go ahead and", "alright"};

constexpr std::array<std::string_view, 12> kCorrectionMarkers = {
    "no",     "sorry",     "i mean", "i meant",   "wait",     "actually",
    "rather", "or rather", "oops",   "make that", "not that", "correction"};

constexpr std::array<Phrase<double>, 8> kTimeUnits = {{{"second", 1.0},
                                                       {"seconds", 1.0},
                                                       {"sec", 1.0},
                                                       {"secs", 1.0},
                                                       {"s", 1.0},
                                                       {"minute", 60.0},
                                                       {"minutes", 60.0},
                                                       {"min", 60.0}}};

// The grammar's own words, which no table above names.
constexpr std::string_view kGrammarWords =
    "the a an any some all every each both of it them they that this those these which who is "
    "was are were be been being will did do does have has had i me my you your there not no "
    "and or then but except for other than apart from besides instead together along with if "
    "where what how many much colour color shape weight weigh see at start beginning first "
    "ago in t time before after earlier previously up down to holding carrying grasping "
    "episode very";

void AddWords(std::unordered_set<std::string>& words, std::string_view phrase) {
  while (!phrase.empty()) {
    const std::size_t space = phrase.find(' ');
    if (space != 0) words.emplace(phrase.substr(0, space));
    if (space == std::string_view::npos) break;
    phrase.remove_prefix(space + 1);
  }
}

template <typename Entry, std::size_t N>
void AddTable(std::unordered_set<std::string>& words, const std::array<Phrase<Entry>, N>& table) {
  for (const Phrase<Entry>& phrase : table) AddWords(words, phrase.words);
}

std::unordered_set<std::string> AllWords() {
  std::unordered_set<std::string> words;
  AddWords(words, kGrammarWords);
  for (std::string_view word : kColours) words.emplace(word);
  for (std::string_view phrase : kPoliteness) AddWords(words, phrase);
  for (std::string_view phrase : kCorrectionMarkers) AddWords(words, phrase);
  AddTable(words, kSizes);
  AddTable(words, kWeights);
  AddTable(words, kOrdinals);
  AddTable(words, kSuperlatives);
  AddTable(words, kManners);
  AddTable(words, kNouns);
  AddTable(words, kVerbs);
  AddTable(words, kEvents);
  AddTable(words, kSpatial);
  AddTable(words, kPutRelations);
  AddTable(words, kViewpoints);
  AddTable(words, kTimeUnits);
  return words;
}

}  // namespace

std::size_t MatchPhrase(std::span<const Token> tokens, std::string_view phrase) {
  std::size_t matched = 0;
  while (!phrase.empty()) {
    const std::size_t space = phrase.find(' ');
    const std::string_view word = phrase.substr(0, space);
    if (matched >= tokens.size() || tokens[matched].text != word) return 0;
    ++matched;
    phrase = space == std::string_view::npos ? std::string_view{} : phrase.substr(space + 1);
  }
  return matched;
}

bool IsColourWord(std::string_view word) {
  return std::find(kColours.begin(), kColours.end(), word) != kColours.end();
}
std::optional<Description::Size> SizeWord(std::string_view word) { return Word(kSizes, word); }
std::optional<Description::Weight> WeightWord(std::string_view word) {
  return Word(kWeights, word);
}
std::optional<int> OrdinalWord(std::string_view word) { return Word(kOrdinals, word); }
std::optional<Superlative> SuperlativeWord(std::string_view word) {
  return Word(kSuperlatives, word);
}
std::optional<Manner> MannerWord(std::string_view word) { return Word(kManners, word); }
std::optional<NounWord> ShapeNoun(std::string_view word) { return Word(kNouns, word); }
std::optional<double> TimeUnit(std::string_view word) { return Word(kTimeUnits, word); }

std::optional<VerbMatch> MatchVerb(std::span<const Token> tokens, bool gerund) {
  std::optional<VerbMatch> best;
  for (const Phrase<VerbEntry>& phrase : kVerbs) {
    if (phrase.entry.gerund != gerund) continue;
    const std::size_t length = MatchPhrase(tokens, phrase.words);
    if (length > 0 && (!best || length > best->length)) {
      best =
          VerbMatch{.verb = phrase.entry.verb, .length = length, .particle = phrase.entry.particle};
    }
  }
  return best;
}

std::optional<EventMatch> MatchEvent(std::span<const Token> tokens, bool by_user) {
  std::optional<EventMatch> best;
  for (const Phrase<EventEntry>& phrase : kEvents) {
    if (phrase.entry.by_user != by_user) continue;
    const std::size_t length = MatchPhrase(tokens, phrase.words);
    if (length > 0 && (!best || length > best->length)) {
      best = EventMatch{.event = phrase.entry.event,
                        .length = length,
                        .particle = phrase.entry.particle,
                        .present = phrase.entry.present};
    }
  }
  return best;
}

std::optional<SpatialPhrase> MatchSpatial(std::span<const Token> tokens) {
  auto best = Longest(kSpatial, tokens);
  if (!best) return std::nullopt;
  SpatialPhrase phrase = best->first;
  phrase.length = best->second;
  return phrase;
}

std::optional<PutPhrase> MatchPutRelation(std::span<const Token> tokens) {
  auto best = Longest(kPutRelations, tokens);
  if (!best) return std::nullopt;
  return PutPhrase{.relation = best->first, .length = best->second};
}

std::optional<ViewpointPhrase> MatchViewpoint(std::span<const Token> tokens) {
  auto best = Longest(kViewpoints, tokens);
  if (!best) return std::nullopt;
  return ViewpointPhrase{.viewer = best->first, .length = best->second};
}

std::size_t MatchPoliteness(std::span<const Token> tokens) {
  std::size_t longest = 0;
  for (std::string_view phrase : kPoliteness) {
    longest = std::max(longest, MatchPhrase(tokens, phrase));
  }
  // "can you see a ball" asks something: only "can you <do>" is a polite command.
  if (longest == 2 && tokens.size() > 2 && tokens[1].text == "you" && tokens[2].text == "see") {
    return 0;
  }
  return longest;
}

std::size_t MatchCorrectionMarker(std::span<const Token> tokens) {
  std::size_t longest = 0;
  for (std::string_view phrase : kCorrectionMarkers) {
    longest = std::max(longest, MatchPhrase(tokens, phrase));
  }
  return longest;
}

bool IsKnownWord(std::string_view word) {
  static const std::unordered_set<std::string> kKnown = AllWords();
  return kKnown.contains(std::string(word));
}

}  // namespace simrip::language
