// SimRip — what-if simulation and prediction: the mental model's state at a tick restored into
// a private World (never the live one, never the store), changed by hand (remove, move, push an
// object), stepped ahead, and read back as predicted tracks and events. "What if I push o1?"
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "query/query_service.hpp"
#include "world/tick_input.hpp"
#include "world/world_model.hpp"

namespace simrip {

inline constexpr double kMaxWhatIfHorizon = 30.0;  //!< seconds simulated past t, at most
inline constexpr double kDefaultWhatIfStep = 0.1;  //!< seconds between predicted samples
inline constexpr std::size_t kMaxWhatIfChanges = 64;
//! Ticks × objects one request may simulate: 30 s of 66 objects at 10 ms, measured at 0.1 s
//! here as they come to rest (under half a second if all kept moving), so no request holds a
//! core for long.
inline constexpr std::int64_t kMaxWhatIfWork = 200'000;
//! A moved object must stay within this of the table centre on each axis, metres, and a push
//! be at most this fast, m/s: beyond them ODE's contacts stop meaning anything.
inline constexpr double kMaxWhatIfCoordinate = 10.0;
inline constexpr double kMaxWhatIfSpeed = 20.0;

//! One change to the world before it is stepped.
struct WorldChange {
  enum class Action : std::uint8_t {
    kRemove,  //!< the object is taken away
    kMove,    //!< the object is put at `value` (its centre, W), keeping its velocity
    kPush,    //!< the object is given the velocity `value` (m/s, W); a ball rolls with it
  };
  Action action = Action::kRemove;
  ObjectId object = 0;
  Vec3 value{};  //!< kMove's position or kPush's velocity; unused by kRemove
  bool operator==(const WorldChange&) const = default;
};

//! What to simulate from the start state.
struct WhatIf {
  double horizon = 1.0;               //!< seconds past t, rounded to whole ticks (at least one)
  double step = kDefaultWhatIfStep;   //!< seconds between samples, whole ticks, at least one, at most the horizon
  std::vector<WorldChange> changes;   //!< applied in order on the first simulated tick
};

struct PredictedSample {
  Tick tick = 0;
  double t = 0.0;   //!< episode seconds, continuing past the start
  Vec3 position{};  //!< metres in W, rounded to micrometres as every answer is
  Vec3 velocity{};  //!< m/s, likewise
  ObjectStatus status = ObjectStatus::kVisible;
  bool operator==(const PredictedSample&) const = default;
};

struct PredictedTrack {
  ObjectId id = 0;
  std::vector<PredictedSample> samples;
  bool operator==(const PredictedTrack&) const = default;
};

struct Prediction {
  Tick tick = 0;          //!< the start state's tick
  double t = 0.0;         //!< and its time
  double horizon = 0.0;   //!< seconds simulated: whole ticks
  double step = 0.0;      //!< seconds between samples: whole ticks
  //! Every object present at the start and not removed, in id order; samples at start + step,
  //! + 2 step, ... and always at the horizon's last tick.
  std::vector<PredictedTrack> tracks;
  std::vector<EventAtTime> events;  //!< what the re-simulation noticed, oldest first
};

//! The changes as the observations of one tick. Moves and pushes are kUpdate observations, so
//! the world treats them as sightings: the object is woken if asleep (which a push needs),
//! counts as visible from then on with last_seen the first simulated tick, and an out-of-view
//! one reports entered_view. A remove is kRemove: the object is gone, with a disappeared event.
TickInput ChangesAsInput(const std::vector<WorldChange>& changes);

//! Restores `start` into a private world of `model`, applies the changes on the first tick,
//! and steps `what_if.horizon` with no further input: the robot holds its last reading and the
//! user's head stays where it was. Deterministic: the same arguments give the same prediction.
//! Errors, before anything is simulated: kBadRequest for a horizon not in (0, kMaxWhatIfHorizon],
//! a step not > 0, more than kMaxWhatIfChanges changes, a change value not finite or beyond its
//! bound, a change to an object gone at the start or removed by an earlier change, more work
//! than kMaxWhatIfWork or more samples than kMaxTrackSamples in all; kUnknownObject for a
//! change to an object not in the start state.
QueryResult<Prediction> PredictWhatIf(const StateAtTime& start, const WorldModel& model, const WhatIf& what_if);

}  // namespace simrip
