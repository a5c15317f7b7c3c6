// SimRip — what-if simulation and prediction on a private world.
#include "query/what_if.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "query/episode_clock.hpp"
#include "query/object_views.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {


std::string Numbered(std::size_t index) { return "changes[" + std::to_string(index) + "]"; }

std::string_view ActionName(WorldChange::Action action) {
  switch (action) {
    case WorldChange::Action::kRemove: return "remove";
    case WorldChange::Action::kMove: return "move";
    case WorldChange::Action::kPush: return "push";
  }
  return "change";
}

QueryResult<void> CheckValue(const WorldChange& change, std::size_t index) {
  const Vec3& v = change.value;
  if (change.action == WorldChange::Action::kRemove) return {};
  if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    return std::unexpected(BadRequestError(Numbered(index) + " has a value that is not a finite number"));
  }
  if (change.action == WorldChange::Action::kMove &&
      std::any_of(v.begin(), v.end(), [](double x) { return std::abs(x) > kMaxWhatIfCoordinate; })) {
    return std::unexpected(BadRequestError(Numbered(index) + " moves " + FormatObjectId(change.object) + " more than " +
                               FormatSeconds(kMaxWhatIfCoordinate) + " m from the table centre on an axis"));
  }
  if (change.action == WorldChange::Action::kPush && std::hypot(v[0], v[1], v[2]) > kMaxWhatIfSpeed) {
    return std::unexpected(BadRequestError(Numbered(index) + " pushes " + FormatObjectId(change.object) + " faster than " +
                               FormatSeconds(kMaxWhatIfSpeed) + " m/s"));
  }
  return {};
}

//! Each change names an object present at the start and not removed by an earlier change.
QueryResult<void> CheckChanges(const StateAtTime& start, const std::vector<WorldChange>& changes) {
  if (changes.size() > kMaxWhatIfChanges) {
    return std::unexpected(BadRequestError(std::to_string(changes.size()) + " changes is more than the limit of " +
                               std::to_string(kMaxWhatIfChanges)));
  }
  std::vector<ObjectId> removed;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const WorldChange& change = changes[i];
    const std::string id = FormatObjectId(change.object);
    const ObjectState* object = start.state.Find(change.object);
    if (object == nullptr) {
      return std::unexpected(QueryError{QueryError::Code::kUnknownObject,
                                        Numbered(i) + ": " + id + " is not in the model at t=" +
                                            FormatSeconds(start.t) + "; see /v1/objects?t=" + FormatSeconds(start.t)});
    }
    if (object->status == ObjectStatus::kGone) {
      return std::unexpected(BadRequestError(Numbered(i) + ": " + id + " is gone at t=" + FormatSeconds(start.t) +
                                 "; only objects present then can be changed"));
    }
    if (std::find(removed.begin(), removed.end(), change.object) != removed.end()) {
      return std::unexpected(BadRequestError(Numbered(i) + " would " + std::string(ActionName(change.action)) + " " + id +
                                 ", which an earlier change removes"));
    }
    if (auto valid = CheckValue(change, i); !valid) return valid;
    if (change.action == WorldChange::Action::kRemove) removed.push_back(change.object);
  }
  return {};
}

//! The objects the prediction follows: present at the start and not removed, in id order.
std::vector<ObjectId> Followed(const StateAtTime& start, const std::vector<WorldChange>& changes) {
  std::vector<ObjectId> ids;
  for (const ObjectState& object : start.state.objects) {
    const bool removed = std::any_of(changes.begin(), changes.end(), [&](const WorldChange& change) {
      return change.object == object.id && change.action == WorldChange::Action::kRemove;
    });
    if (object.status != ObjectStatus::kGone && !removed) ids.push_back(object.id);
  }
  return ids;  // creation order is id order: ids are handed out counting up
}

void Sample(const WorldState& state, const EpisodeClock& clock, Prediction& prediction) {
  for (PredictedTrack& track : prediction.tracks) {
    const ObjectView view = ViewOf(*state.Find(track.id), clock);
    track.samples.push_back({state.tick, clock.SecondsOf(state.tick), view.position, view.velocity, view.status});
  }
}

}  // namespace

TickInput ChangesAsInput(const std::vector<WorldChange>& changes) {
  TickInput input;
  for (const WorldChange& change : changes) {
    Observation o;
    o.object = change.object;
    switch (change.action) {
      case WorldChange::Action::kRemove: o.kind = ObservationKind::kRemove; break;
      case WorldChange::Action::kMove:
        o.kind = ObservationKind::kUpdate;
        o.position = change.value;
        break;
      case WorldChange::Action::kPush:
        o.kind = ObservationKind::kUpdate;
        o.velocity = change.value;
        break;
    }
    input.observations.push_back(o);
  }
  return input;
}

QueryResult<Prediction> PredictWhatIf(const StateAtTime& start, const WorldModel& model, const WhatIf& what_if) {
  if (!(what_if.horizon > 0.0 && what_if.horizon <= kMaxWhatIfHorizon)) {
    return std::unexpected(BadRequestError("horizon must be more than 0 and at most " + FormatSeconds(kMaxWhatIfHorizon) +
                               " seconds"));
  }
  if (!(what_if.step > 0.0 && std::isfinite(what_if.step))) {
    return std::unexpected(BadRequestError("step must be a number of seconds more than 0, e.g. 0.1"));
  }
  if (auto valid = CheckChanges(start, what_if.changes); !valid) return std::unexpected(valid.error());
  const EpisodeClock clock(model.dt);
  const Tick horizon = clock.StepTicks(what_if.horizon);
  // A step past the horizon samples only its end; clamped first so a huge step cannot overflow.
  const Tick step = clock.StepTicks(std::min(what_if.step, what_if.horizon));
  const std::vector<ObjectId> followed = Followed(start, what_if.changes);
  const std::int64_t work = horizon * std::max<std::int64_t>(1, static_cast<std::int64_t>(followed.size()));
  if (work > kMaxWhatIfWork) {
    return std::unexpected(BadRequestError("simulating " + std::to_string(horizon) + " ticks of " + std::to_string(followed.size()) +
                               " objects is " + std::to_string(work) + " object-ticks, more than the limit of " +
                               std::to_string(kMaxWhatIfWork) + "; shorten the horizon"));
  }
  const std::int64_t samples = static_cast<std::int64_t>(followed.size()) * (horizon / step + 1);
  if (samples > static_cast<std::int64_t>(kMaxTrackSamples)) {
    return std::unexpected(BadRequestError("this prediction would have " + std::to_string(samples) +
                               " samples, more than the limit of " + std::to_string(kMaxTrackSamples) +
                               "; use a larger step"));
  }

  Prediction prediction;
  prediction.tick = start.tick;
  prediction.t = start.t;
  prediction.horizon = clock.SecondsOf(horizon);
  prediction.step = clock.SecondsOf(step);
  for (ObjectId id : followed) prediction.tracks.push_back({id, {}});
  World world(model, start.state);
  const TickInput changes = ChangesAsInput(what_if.changes);
  std::vector<Event> events;
  for (Tick k = 1; k <= horizon; ++k) {
    world.Step(k == 1 ? changes : TickInput{}, events);
    if (k % step == 0 || k == horizon) Sample(world.Save(), clock, prediction);
  }
  prediction.events.reserve(events.size());
  for (const Event& event : events) prediction.events.push_back({clock.SecondsOf(event.tick), event});
  return prediction;
}

}  // namespace simrip
