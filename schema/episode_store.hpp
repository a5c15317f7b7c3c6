// SimRip — the SQLite episode store: one episode per file, append-only log plus keyframes.
#pragma once

#include <cstdint>
#include <expected>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "schema/episode_rows.hpp"

namespace simrip {

struct StoreError {
  enum class Code {
    kNotFound,       //!< no such file
    kExists,         //!< refusing to overwrite an existing file
    kNotAnEpisode,   //!< not SQLite, or SQLite without SimRip's tables
    kNewerVersion,   //!< written by a newer SimRip
    kCorrupt,        //!< truncated or damaged
    kDiskFull,
    kIo,
  };
  Code code;
  std::string message;  //!< one line, names the file and what to do
};

//! Limits an episode file may not exceed; defaults mean none.
struct WriterOptions {
  std::int64_t max_file_bytes = 0;  //!< > 0: further rows fail with kDiskFull beyond this size
};

//! Appends one episode. Rows go into an open transaction; Commit() makes them durable
//! together with the committed tick, so a killed recorder leaves every committed tick intact.
//!
//! Add* never report failure themselves: the first SQLite failure (disk full, I/O) is kept, the
//! rest of the transaction is dropped, and Commit/Finish return it, now and on every later
//! call, leaving what was committed before intact. Misuse (inputs out of order, a commit going
//! backwards, anything after Finish) throws std::logic_error.
class EpisodeWriter {
 public:
  //! Creates `path`, which must not exist (kExists), with the schema and `meta`, in WAL mode.
  static std::expected<std::unique_ptr<EpisodeWriter>, StoreError> Create(
      const std::filesystem::path& path, const EpisodeMeta& meta, const WriterOptions& options = {});
  ~EpisodeWriter();  //!< drops what was added since the last Commit and closes

  //! An object that appeared. Adding an id again replaces its properties; first_tick keeps
  //! the earliest tick given.
  void AddObject(const ObjectRow& object);
  //! The input that drove the step into `tick`; ticks must be consecutive (the first may be any).
  void AddInput(Tick tick, const Bytes& input);
  void AddKeyframe(Tick tick, const Bytes& state);  //!< the encoded WorldState at `tick`; replaces
  void AddTrack(const TrackRow& row);               //!< replaces a row with the same id and tick
  void AddEvent(const Event& event);
  //! Logs a command, or its end: a row with the same seq is replaced.
  void AddCommand(const CommandRow& command);
  //! Everything added so far becomes durable; `through` (never decreasing) becomes the latest
  //! committed tick.
  std::expected<void, StoreError> Commit(Tick through);
  //! Marks the episode finished (a clean stop), commits, and leaves WAL mode so the episode is
  //! one plain file; if a reader still has it open, it stays in WAL mode, readable either way.
  std::expected<void, StoreError> Finish(Tick through);

 private:
  struct Impl;
  explicit EpisodeWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

//! Thrown by EpisodeReader when SQLite fails mid-read (a file damaged after it was opened).
struct StoreFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! Reads one episode file, read-only. Not thread-safe: use one reader per thread.
class EpisodeReader {
 public:
  static std::expected<std::unique_ptr<EpisodeReader>, StoreError> Open(
      const std::filesystem::path& path);
  ~EpisodeReader();

  const EpisodeMeta& meta() const;
  //! The latest committed tick (re-read: the file may be growing); -1 until the writer's first
  //! Commit, since before that not even tick 0's keyframe is in the file.
  Tick LatestTick();
  bool Finished();         //!< true once the recorder stopped cleanly
  std::int64_t SizeBytes();  //!< the file on disk, WAL included

  //! The latest keyframe at or before `tick`.
  std::optional<std::pair<Tick, Bytes>> KeyframeAtOrBefore(Tick tick);
  //! Inputs for ticks first..last inclusive, in order; fewer if not all are committed.
  std::vector<Bytes> Inputs(Tick first, Tick last);

  std::vector<ObjectRow> Objects();
  std::optional<ObjectRow> Object(ObjectId id);

  std::optional<TrackRow> TrackAtOrBefore(ObjectId id, Tick tick);
  std::vector<TrackRow> Track(ObjectId id, Tick from, Tick to);

  //! Events with from <= tick <= to, in order, at most `limit` of them; filters are optional.
  //! `object` matches either object of an event (both partners of a collision).
  std::vector<Event> Events(Tick from, Tick to, std::optional<EventType> type = std::nullopt,
                            std::optional<ObjectId> object = std::nullopt,
                            std::optional<std::int64_t> limit = std::nullopt);
  //! The command log in the order taken up; empty in a file older than the log (version 2).
  std::vector<CommandRow> Commands();

 private:
  struct Impl;
  explicit EpisodeReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

//! What a list of episodes shows of one file, read without opening it for queries.
struct EpisodeSummary {
  std::string episode_id;
  std::string scenario;
  std::string scene_file;  //!< empty unless recorded from a scene file
  std::uint64_t seed = 0;
  std::string started_at;
  std::int64_t dt_ns = 0;
  Tick latest_tick = -1;
  bool finished = false;
  std::int64_t object_count = 0;
  std::int64_t size_bytes = 0;  //!< the file on disk, WAL included
};

//! Reads `path`'s episode row, object count and size on disk, and closes the file again: no
//! model, scene or prepared queries, so far cheaper than EpisodeReader::Open. Fails as Open does.
std::expected<EpisodeSummary, StoreError> SummarizeEpisode(const std::filesystem::path& path);

}  // namespace simrip
