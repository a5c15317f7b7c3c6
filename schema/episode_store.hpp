// SimRip — the SQLite episode store: one episode per file, append-only log plus keyframes.
#pragma once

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

//! Appends one episode. Rows go into an open transaction; Commit() makes them durable
//! together with the committed tick, so a killed recorder leaves every committed tick intact.
class EpisodeWriter {
 public:
  static std::expected<std::unique_ptr<EpisodeWriter>, StoreError> Create(
      const std::filesystem::path& path, const EpisodeMeta& meta);
  ~EpisodeWriter();  //!< commits nothing further; switches a cleanly closed file out of WAL

  void AddObject(const ObjectRow& object);
  void AddInput(Tick tick, const Bytes& input);     //!< the input that drove the step into `tick`
  void AddKeyframe(Tick tick, const Bytes& state);  //!< the encoded WorldState at `tick`
  void AddTrack(const TrackRow& row);
  void AddEvent(const Event& event);
  //! Everything added so far becomes durable; `through` becomes the latest committed tick.
  std::expected<void, StoreError> Commit(Tick through);
  //! Marks the episode finished (a clean stop) and commits.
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
  Tick LatestTick();       //!< the latest committed tick (re-read: the file may be growing)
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

  //! Events with from <= tick <= to, in order; filters are optional.
  std::vector<Event> Events(Tick from, Tick to, std::optional<EventType> type = std::nullopt,
                            std::optional<ObjectId> object = std::nullopt);

 private:
  struct Impl;
  explicit EpisodeReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace simrip
