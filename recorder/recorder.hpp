// SimRip — the recorder: steps the mental model and writes every tick into the episode store.
#pragma once

#include <expected>
#include <unordered_map>
#include <vector>

#include "schema/episode_store.hpp"
#include "world/world.hpp"

namespace simrip {

struct RecorderOptions {
  Tick keyframe_period = 50;  //!< a full snapshot every 0.5 s at 100 Hz
  Tick track_period = 10;     //!< the SQL-readable track samples at 10 Hz
  Tick commit_period = 100;   //!< at most 1 s of data uncommitted at 100 Hz
};

//! Owns the live world. Track rows are written on the track grid, and only for objects whose
//! rounded state changed since their last row, so "latest row at or before a grid tick" is
//! that tick's state; objects at rest cost nothing.
class Recorder {
 public:
  Recorder(const WorldModel& model, EpisodeWriter& writer, const RecorderOptions& options);

  //! Steps the world with `input` and stores the tick; commits when a commit is due.
  std::expected<void, StoreError> Step(const TickInput& input);
  //! Logs a command of the robot's with the tick about to be stepped, or its end.
  void LogCommand(const CommandRow& row) { writer_.AddCommand(row); }
  //! Commits what is pending now rather than at the next commit tick (time standing still).
  std::expected<void, StoreError> Flush();
  //! Commits what is pending and marks the episode finished.
  std::expected<void, StoreError> Finish();

  const World& world() const { return world_; }
  Tick committed_tick() const { return committed_; }

 private:
  void WriteTrack(const WorldState& state);

  World world_;
  EpisodeWriter& writer_;
  RecorderOptions options_;
  std::vector<Event> events_;
  std::unordered_map<ObjectId, TrackRow> last_rows_;
  Tick committed_ = 0;
};

//! What an object's track row says at a tick: its state rounded to micrometres.
TrackRow TrackRowOf(const ObjectState& object, Tick tick);

}  // namespace simrip
