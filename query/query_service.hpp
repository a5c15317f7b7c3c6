// SimRip — the questions the store can answer, as the server asks them.
#pragma once

#include <cstddef>
#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "world/event.hpp"
#include "world/tick_input.hpp"
#include "world/types.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! Why a question has no answer. Kept distinct all the way to the HTTP status (docs/ARCHITECTURE.md, section 5).
struct QueryError {
  enum class Code {
    kBadRequest,     //!< 400
    kUnknownObject,  //!< 404: no such object in this episode
    kUnknownEpisode, //!< 404: no such episode on this server
    kNotYetSeen,     //!< 404: the object exists later, not at that time
    kBeforeHistory,  //!< 416: before the episode's first tick
    kAfterLatest,    //!< 416: after the latest committed tick
    kInternal,       //!< 500: the episode file failed under us
  };
  Code code;
  std::string message;  //!< says what to do: "the episode ends at t=84.20; use t<=84.20"
};

template <typename T>
using QueryResult = std::expected<T, QueryError>;

//! A kBadRequest error: the request itself is wrong, `message` says how.
inline QueryError BadRequestError(std::string message) { return {QueryError::Code::kBadRequest, std::move(message)}; }

//! A time as the API takes it: seconds since the episode start, or the latest tick.
struct TimeSpec {
  bool latest = false;
  double seconds = 0.0;
  static TimeSpec Latest() { return {true, 0.0}; }
  static TimeSpec At(double seconds) { return {false, seconds}; }
};

struct ObjectView {
  ObjectId id = 0;
  ObjectProperties properties;
  Vec3 position{};  //!< metres in W, rounded to micrometres
  Vec3 velocity{};  //!< m/s, rounded to micrometres per second
  ObjectStatus status = ObjectStatus::kVisible;
  double last_seen = 0.0;  //!< seconds
  std::optional<double> weight;  //!< kg, as the robot last weighed it; absent until then
};

struct RobotView {
  RobotReading reading;
  Vec3 head_position{};
  std::array<double, 4> head_quaternion{1.0, 0.0, 0.0, 0.0};  //!< w, x, y, z
  std::optional<ObjectId> holding;  //!< "what was the robot holding at t": its last grasp not yet released
};

struct WorldView {
  Tick tick = 0;
  double t = 0.0;
  std::vector<ObjectView> objects;  //!< every object that has appeared by then, gone included
  std::optional<RobotView> robot;
  std::optional<Vec3> user_head;
};

struct ObjectAtTime {
  Tick tick = 0;
  double t = 0.0;
  ObjectView object;
};

struct TrackSample {
  Tick tick = 0;
  double t = 0.0;
  Vec3 position{};
  ObjectStatus status = ObjectStatus::kVisible;
};

//! One event with its time.
struct EventAtTime {
  double t = 0.0;
  Event event;  //!< event.tick is the tick
};

//! The full state of the mental model at a tick: what renders and what-if simulations start from.
struct StateAtTime {
  Tick tick = 0;
  double t = 0.0;
  WorldState state;
};

//! What /v1/health and bookkeeping need: cheap enough to ask on every request.
struct EpisodeStatus {
  std::string id;
  Tick latest_tick = 0;
  double t_latest = 0.0;
  bool recording = false;
};

struct EpisodeInfo {
  std::string id;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string started_at;
  double dt = 0.01;
  Tick latest_tick = 0;
  double t_latest = 0.0;
  bool recording = false;
  std::size_t object_count = 0;
  std::int64_t size_bytes = 0;
  std::string scene_file;  //!< the scene file it was recorded from; empty for a built-in scenario
  bool finished = false;   //!< the recorder stopped cleanly: the episode will not grow
};

//! A track longer than this is refused with bad_request, so one request cannot build a huge answer.
inline constexpr std::size_t kMaxTrackSamples = 100'000;
//! An events answer longer than this is refused with bad_request: narrow from..to or filter.
inline constexpr std::size_t kMaxEvents = 100'000;

//! Answers from a stored episode. Implementations are thread-safe and never touch a live world.
class QueryService {
 public:
  virtual ~QueryService() = default;

  virtual QueryResult<EpisodeStatus> Status() const = 0;
  virtual QueryResult<EpisodeInfo> Episode() const = 0;
  virtual QueryResult<WorldView> WorldAt(TimeSpec t) const = 0;
  virtual QueryResult<ObjectAtTime> ObjectAt(ObjectId id, TimeSpec t) const = 0;
  //! Samples at from, from+step, ... up to `to` inclusive; statuses show where the object
  //! had not yet appeared (those ticks are skipped) or was gone.
  virtual QueryResult<std::vector<TrackSample>> Track(ObjectId id, TimeSpec from, TimeSpec to,
                                                      double step) const = 0;
  //! Events with from <= tick <= to, oldest first; `object` matches either partner of a
  //! collision. More than kMaxEvents is a bad_request.
  virtual QueryResult<std::vector<EventAtTime>> Events(TimeSpec from, TimeSpec to,
                                                       std::optional<EventType> type,
                                                       std::optional<ObjectId> object) const = 0;
  //! The exact state at t, as a restored world would hold it.
  virtual QueryResult<StateAtTime> StateAt(TimeSpec t) const = 0;
  //! The world description the episode was recorded with (constant for its life).
  virtual const WorldModel& Model() const = 0;
};

}  // namespace simrip
