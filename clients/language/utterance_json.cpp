// SimRip — Utterance to JSON (see utterance_json.hpp).
#include "clients/language/utterance_json.hpp"

#include <string_view>

namespace simrip::language {
namespace {

using nlohmann::json;

std::string_view Name(Perspective viewer) {
  return viewer == Perspective::kSpeaker ? "speaker" : "robot";
}

std::string_view Name(Relation relation) {
  switch (relation) {
    case Relation::kLeftOf:
      return "left_of";
    case Relation::kRightOf:
      return "right_of";
    case Relation::kInFrontOf:
      return "in_front_of";
    case Relation::kBehind:
      return "behind";
    case Relation::kNear:
      return "near";
    case Relation::kFar:
      return "far";
    case Relation::kClosestTo:
      return "closest_to";
    case Relation::kBetween:
      return "between";
  }
  return "unknown";
}

std::string_view Name(TimeRef::Kind kind) {
  switch (kind) {
    case TimeRef::Kind::kNow:
      return "now";
    case TimeRef::Kind::kPast:
      return "past";
    case TimeRef::Kind::kStart:
      return "start";
    case TimeRef::Kind::kAgo:
      return "ago";
    case TimeRef::Kind::kAt:
      return "at";
    case TimeRef::Kind::kBeforeEvent:
      return "before_event";
    case TimeRef::Kind::kAfterEvent:
      return "after_event";
    case TimeRef::Kind::kFuture:
      return "future";
  }
  return "unknown";
}

std::string_view Name(HistoryClause::Kind kind) {
  switch (kind) {
    case HistoryClause::Kind::kHeldByRobot:
      return "held_by_robot";
    case HistoryClause::Kind::kMovedByUser:
      return "moved_by_user";
    case HistoryClause::Kind::kTouchedByRobot:
      return "touched_by_robot";
    case HistoryClause::Kind::kReleasedByRobot:
      return "released_by_robot";
    case HistoryClause::Kind::kWeighedByRobot:
      return "weighed_by_robot";
  }
  return "unknown";
}

std::string_view Name(Superlative superlative) {
  switch (superlative) {
    case Superlative::kBiggest:
      return "biggest";
    case Superlative::kSmallest:
      return "smallest";
    case Superlative::kLeftmost:
      return "leftmost";
    case Superlative::kRightmost:
      return "rightmost";
    case Superlative::kNearest:
      return "nearest";
    case Superlative::kFarthest:
      return "farthest";
    case Superlative::kHeaviest:
      return "heaviest";
    case Superlative::kLightest:
      return "lightest";
  }
  return "unknown";
}

std::string_view Name(Description::Determiner determiner) {
  switch (determiner) {
    case Description::Determiner::kThe:
      return "the";
    case Description::Determiner::kA:
      return "a";
    case Description::Determiner::kAll:
      return "all";
    case Description::Determiner::kIt:
      return "it";
  }
  return "unknown";
}

std::string_view Name(Description::Shape shape) {
  switch (shape) {
    case Description::Shape::kAny:
      return "any";
    case Description::Shape::kBall:
      return "ball";
    case Description::Shape::kBlock:
      return "block";
  }
  return "unknown";
}

std::string_view Name(Description::Join join) {
  switch (join) {
    case Description::Join::kNone:
      return "none";
    case Description::Join::kAnd:
      return "and";
    case Description::Join::kOr:
      return "or";
  }
  return "unknown";
}

std::string_view Name(Action::Verb verb) {
  switch (verb) {
    case Action::Verb::kTouch:
      return "touch";
    case Action::Verb::kPickUp:
      return "pick_up";
    case Action::Verb::kLift:
      return "lift";
    case Action::Verb::kPut:
      return "put";
    case Action::Verb::kWeigh:
      return "weigh";
    case Action::Verb::kLookAt:
      return "look_at";
    case Action::Verb::kPointAt:
      return "point_at";
    case Action::Verb::kGiveMe:
      return "give_me";
    case Action::Verb::kDrop:
      return "drop";
  }
  return "unknown";
}

std::string_view Name(PutRelation put) {
  switch (put) {
    case PutRelation::kOn:
      return "on";
    case PutRelation::kNextTo:
      return "next_to";
    case PutRelation::kBehind:
      return "behind";
    case PutRelation::kInFrontOf:
      return "in_front_of";
    case PutRelation::kBetween:
      return "between";
    case PutRelation::kAwayFrom:
      return "away_from";
    case PutRelation::kLeftOf:
      return "left_of";
    case PutRelation::kRightOf:
      return "right_of";
    case PutRelation::kOtherSideOf:
      return "other_side_of";
    case PutRelation::kUnder:
      return "under";
  }
  return "unknown";
}

std::string_view Name(Manner manner) {
  switch (manner) {
    case Manner::kNormal:
      return "normal";
    case Manner::kSlowly:
      return "slowly";
    case Manner::kQuickly:
      return "quickly";
  }
  return "unknown";
}

std::string_view Name(Question::Kind kind) {
  switch (kind) {
    case Question::Kind::kWhere:
      return "where";
    case Question::Kind::kWhat:
      return "what";
    case Question::Kind::kWhatColour:
      return "what_colour";
    case Question::Kind::kWhatShape:
      return "what_shape";
    case Question::Kind::kHowHeavy:
      return "how_heavy";
    case Question::Kind::kHowMany:
      return "how_many";
    case Question::Kind::kWhatHolding:
      return "what_holding";
    case Question::Kind::kIsThere:
      return "is_there";
    case Question::Kind::kIsIt:
      return "is_it";
    case Question::Kind::kWhatMoved:
      return "what_moved";
    case Question::Kind::kWhatTouched:
      return "what_touched";
    case Question::Kind::kWhatWeighed:
      return "what_weighed";
    case Question::Kind::kWhatReleased:
      return "what_released";
    case Question::Kind::kWhich:
      return "which";
    case Question::Kind::kWhereWillBe:
      return "where_will_be";
  }
  return "unknown";
}

json ToJson(const SpatialClause& clause) {
  json out = {{"relation", Name(clause.relation)},
              {"viewer", Name(clause.viewer)},
              {"refs", clause.refs},
              {"time", ToJson(clause.time)}};
  if (clause.body) out["body"] = Name(*clause.body);
  return out;
}

json ToJson(const Description& description, std::size_t index) {
  json out = {{"index", index},
              {"text", description.text},
              {"determiner", Name(description.determiner)},
              {"shape", Name(description.shape)}};
  if (description.colour) out["colour"] = *description.colour;
  if (description.size) {
    out["size"] = description.size == Description::Size::kSmall ? "small" : "large";
  }
  if (description.weight) {
    out["weight"] = description.weight == Description::Weight::kHeavy ? "heavy" : "light";
  }
  if (description.ordinal) out["ordinal"] = *description.ordinal;
  if (description.count) out["count"] = *description.count;
  if (description.superlative) out["superlative"] = Name(*description.superlative);
  if (description.superlative_ref) out["superlative_ref"] = ToJson(*description.superlative_ref);
  for (const SpatialClause& clause : description.spatial) out["spatial"].push_back(ToJson(clause));
  for (const HistoryClause& history : description.history) {
    out["history"].push_back({{"kind", Name(history.kind)}, {"time", ToJson(history.time)}});
  }
  if (!description.except.empty()) out["except"] = description.except;
  if (description.join != Description::Join::kNone) {
    out["join"] = Name(description.join);
    out["parts"] = description.parts;
  }
  return out;
}

json ToJson(const Action& action) {
  json out = {
      {"verb", Name(action.verb)}, {"object", action.object}, {"manner", Name(action.manner)}};
  if (action.instrument >= 0) out["instrument"] = action.instrument;
  if (action.verb == Action::Verb::kPut) {
    out["destination"] = action.destination;
    if (!action.destination.empty()) out["put"] = Name(action.put);  // none: put it down
  }
  return out;
}

}  // namespace

json ToJson(const TimeRef& time) {
  json out = {{"kind", Name(time.kind)}};
  switch (time.kind) {
    case TimeRef::Kind::kAgo:
    case TimeRef::Kind::kAt:
    case TimeRef::Kind::kFuture:
      out["seconds"] = time.seconds;
      break;
    case TimeRef::Kind::kBeforeEvent:
    case TimeRef::Kind::kAfterEvent:
      out["event"] = time.event;
      out["event_object"] = time.event_object;
      break;
    default:
      break;
  }
  return out;
}

json ToJson(const Utterance& utterance) {
  json out = {
      {"text", utterance.text}, {"descriptions", json::array()}, {"actions", json::array()}};
  for (std::size_t i = 0; i < utterance.descriptions.size(); ++i) {
    out["descriptions"].push_back(ToJson(utterance.descriptions[i], i));
  }
  for (const Action& action : utterance.actions) out["actions"].push_back(ToJson(action));
  if (utterance.question) {
    out["question"] = {{"kind", Name(utterance.question->kind)},
                       {"subject", utterance.question->subject},
                       {"time", ToJson(utterance.question->time)}};
    if (!utterance.question->predicate.empty()) out["question"]["predicate"] = utterance.question->predicate;
    if (utterance.question->test >= 0) out["question"]["test"] = utterance.question->test;
  }
  if (utterance.condition) {
    out["condition"] = {{"description", utterance.condition->description},
                        {"negated", utterance.condition->negated}};
  }
  out["corrected"] = utterance.corrected;
  out["declined"] = utterance.declined;
  return out;
}

}  // namespace simrip::language
