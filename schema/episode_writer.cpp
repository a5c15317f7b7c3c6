// SimRip — EpisodeWriter: appends one episode to a new SQLite file, one transaction per Commit.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "database/database.hpp"
#include "schema/episode_store.hpp"
#include "schema/input_chunk.hpp"
#include "schema/migrations.hpp"
#include "database/statement.hpp"
#include "schema/store_errors.hpp"

namespace simrip {
namespace {

constexpr std::int64_t kPageSize = 4096;

constexpr const char* kInsertEpisode = R"(
INSERT INTO episode (singleton, episode_id, scenario, seed, software_version, started_at, dt_ns,
                     keyframe_period, track_period, model, scene, scene_file)
VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11))";

constexpr const char* kUpsertObject = R"(
INSERT INTO objects (id, shape, radius_m, size_x_m, size_y_m, size_z_m, color_name,
                     color_r, color_g, color_b, mass_kg, first_tick)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)
ON CONFLICT (id) DO UPDATE SET
  shape = excluded.shape, radius_m = excluded.radius_m, size_x_m = excluded.size_x_m,
  size_y_m = excluded.size_y_m, size_z_m = excluded.size_z_m, color_name = excluded.color_name,
  color_r = excluded.color_r, color_g = excluded.color_g, color_b = excluded.color_b,
  mass_kg = excluded.mass_kg, first_tick = min(first_tick, excluded.first_tick))";

constexpr const char* kPutKeyframe = "INSERT OR REPLACE INTO keyframes (tick, state) VALUES (?1, ?2)";

// A chunk is written again, longer, at every commit until it is full: the row keyed by its
// first tick is replaced.
constexpr const char* kPutChunk =
    "INSERT OR REPLACE INTO input_chunks (first_tick, tick_count, records) VALUES (?1, ?2, ?3)";

constexpr const char* kPutTrack = R"(
INSERT OR REPLACE INTO track (object_id, tick, x_um, y_um, z_um, vx_um_s, vy_um_s, vz_um_s, status,
                             unseen_ticks)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10))";

constexpr const char* kInsertEvent =
    "INSERT INTO events (tick, type, object_id, other_id) VALUES (?1, ?2, ?3, ?4)";

constexpr const char* kPutCommand =
    "INSERT OR REPLACE INTO commands (seq, tick, action, command, end_tick, outcome) VALUES (?1, ?2, ?3, ?4, ?5, ?6)";

constexpr const char* kSetLatest = "UPDATE episode SET latest_tick = ?1, finished = ?2";

// 0 means "no object" in an Event; the table says so with NULL.
std::optional<ObjectId> NullIfZero(ObjectId id) {
  return id == 0 ? std::nullopt : std::optional<ObjectId>(id);
}

// An empty scene or scene file name means none; the table says so with NULL.
std::optional<std::string_view> NullIfEmpty(const std::string& text) {
  return text.empty() ? std::nullopt : std::optional<std::string_view>(text);
}

void RemoveEpisodeFiles(const std::filesystem::path& path) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::path file = path;
    file += suffix;
    std::filesystem::remove(file, ignored);
  }
}

// Creating the file with O_EXCL makes "refuse an existing path" atomic: two recorders started
// on one path cannot both get it. SQLite then opens the empty file as a new database.
std::optional<StoreError> CreateExclusive(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd >= 0) {
    ::close(fd);
    return std::nullopt;
  }
  const int error = errno;
  if (error == EEXIST) {
    return StoreError{StoreError::Code::kExists,
                      path.string() + ": already exists; refusing to overwrite an episode, "
                                      "choose a new path"};
  }
  return StoreError{error == ENOSPC ? StoreError::Code::kDiskFull : StoreError::Code::kIo,
                    path.string() + ": cannot create: " + std::strerror(error)};
}

}  // namespace

struct EpisodeWriter::Impl {
  Impl(const std::filesystem::path& file, Database opened)
      : path(file), db(std::move(opened)) {}

  //! Runs `work` unless a failure is already kept; keeps the first SqliteError and drops the
  //! open transaction, so nothing after it can reach the file.
  template <typename Work>
  void Try(std::string_view doing, Work&& work) {
    if (failure) return;
    try {
      work();
    } catch (const SqliteError& error) {
      failure = ToStoreError(error, path, doing);
      RollBack();
    }
  }

  void RollBack() noexcept {
    if (sqlite3_get_autocommit(db.get()) != 0) return;
    try {
      rollback.Run();
    } catch (const SqliteError&) {
      // Closing the connection rolls back too; nothing more can be done here.
    }
  }

  void WriteChunk() {
    Try("write the input log", [&] { put_chunk.Run(chunk_first, chunk_count, chunk_records); });
    chunk_dirty = false;
  }

  void RequireOpen(const char* what) const {
    if (finished) throw std::logic_error(std::string("EpisodeWriter::") + what + " after Finish");
  }

  std::expected<void, StoreError> CommitThrough(Tick through, bool finish) {
    RequireOpen(finish ? "Finish" : "Commit");
    if (through < committed) {
      throw std::logic_error("EpisodeWriter: commit through tick " + std::to_string(through) +
                             " after tick " + std::to_string(committed));
    }
    if (chunk_dirty) WriteChunk();
    Try("commit", [&] {
      set_latest.Run(through, finish ? 1 : 0);
      commit.Run();
      committed = through;
      if (!finish) begin.Run();
    });
    if (failure) return std::unexpected(*failure);
    return {};
  }

  std::filesystem::path path;
  Database db;
  Statement begin{db, "BEGIN"};
  Statement commit{db, "COMMIT"};
  Statement rollback{db, "ROLLBACK"};
  Statement upsert_object{db, kUpsertObject};
  Statement put_keyframe{db, kPutKeyframe};
  Statement put_chunk{db, kPutChunk};
  Statement put_track{db, kPutTrack};
  Statement insert_event{db, kInsertEvent};
  Statement put_command{db, kPutCommand};
  Statement set_latest{db, kSetLatest};

  std::optional<StoreError> failure;  //!< the first failure; every later Commit returns it
  Tick committed = -1;  //!< nothing is committed before the first Commit
  bool finished = false;

  std::optional<Tick> next_input;  //!< the tick the next AddInput must carry
  Tick chunk_first = 0;
  std::int64_t chunk_count = 0;
  Bytes chunk_records;
  bool chunk_dirty = false;  //!< the buffered chunk has inputs the file does not
};

EpisodeWriter::EpisodeWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

EpisodeWriter::~EpisodeWriter() {
  if (!impl_->finished) impl_->RollBack();
}

std::expected<std::unique_ptr<EpisodeWriter>, StoreError> EpisodeWriter::Create(
    const std::filesystem::path& path, const EpisodeMeta& meta, const WriterOptions& options) {
  if (meta.dt_ns <= 0 || meta.keyframe_period <= 0 || meta.track_period <= 0) {
    throw std::invalid_argument(
        "EpisodeWriter::Create: dt_ns, keyframe_period and track_period must be > 0");
  }
  if (auto error = CreateExclusive(path)) return std::unexpected(*error);

  std::string doing = "open";
  std::optional<StoreError> error;
  try {
    Database db(path, SQLITE_OPEN_READWRITE);
    // The page size must be set before the first table exists, and WAL after it.
    doing = "set up";
    db.SetPragma("page_size", kPageSize);
    if (db.Pragma("journal_mode = WAL") != "wal") {
      throw SqliteError(SQLITE_IOERR, "the file system does not support WAL mode");
    }
    // In WAL mode NORMAL loses no committed transaction when the process dies, only (at
    // worst) the last ones when the machine loses power.
    db.Exec("PRAGMA synchronous = NORMAL");
    if (options.max_file_bytes > 0) {
      db.SetPragma("max_page_count", std::max<std::int64_t>(1, options.max_file_bytes / kPageSize));
    }
    if (auto migrated = Migrate(db, path); !migrated) {
      error = migrated.error();
    } else {
      doing = "write the episode metadata";
      Statement(db, kInsertEpisode, Statement::kOnce)
          .Run(meta.episode_id, meta.scenario, meta.seed, meta.software_version, meta.started_at,
               meta.dt_ns, meta.keyframe_period, meta.track_period, meta.model,
               NullIfEmpty(meta.scene), NullIfEmpty(meta.scene_file));
      doing = "prepare the episode's statements";
      auto impl = std::make_unique<Impl>(path, std::move(db));
      impl->begin.Run();
      return std::unique_ptr<EpisodeWriter>(new EpisodeWriter(std::move(impl)));
    }
  } catch (const SqliteError& failure) {
    error = ToStoreError(failure, path, doing);
  }
  // The connection is closed by now; the half-made file is ours and of no use to anyone.
  RemoveEpisodeFiles(path);
  return std::unexpected(*error);
}

void EpisodeWriter::AddObject(const ObjectRow& object) {
  impl_->RequireOpen("AddObject");
  const ObjectProperties& p = object.properties;
  impl_->Try("write an object", [&] {
    impl_->upsert_object.Run(object.id, ShapeName(p.shape), p.radius, p.size[0], p.size[1],
                             p.size[2], p.color.name, p.color.rgb[0], p.color.rgb[1],
                             p.color.rgb[2], p.mass, object.first_tick);
  });
}

void EpisodeWriter::AddInput(Tick tick, const Bytes& input) {
  Impl& w = *impl_;
  w.RequireOpen("AddInput");
  if (w.next_input && tick != *w.next_input) {
    throw std::logic_error("EpisodeWriter::AddInput: tick " + std::to_string(tick) +
                           " where tick " + std::to_string(*w.next_input) +
                           " was due; inputs must be consecutive");
  }
  w.next_input = tick + 1;
  if (w.failure) return;
  if (w.chunk_count == 0) w.chunk_first = tick;
  AppendRecord(w.chunk_records, input);
  ++w.chunk_count;
  w.chunk_dirty = true;
  if (w.chunk_count == kInputChunkTicks) {
    w.WriteChunk();
    w.chunk_count = 0;
    w.chunk_records.clear();
  }
}

void EpisodeWriter::AddKeyframe(Tick tick, const Bytes& state) {
  impl_->RequireOpen("AddKeyframe");
  impl_->Try("write a keyframe", [&] { impl_->put_keyframe.Run(tick, state); });
}

void EpisodeWriter::AddTrack(const TrackRow& row) {
  impl_->RequireOpen("AddTrack");
  impl_->Try("write the track", [&] {
    impl_->put_track.Run(row.id, row.tick, row.position_um[0], row.position_um[1],
                         row.position_um[2], row.velocity_um_s[0], row.velocity_um_s[1],
                         row.velocity_um_s[2], static_cast<int>(row.status),
                         row.tick - row.last_seen);
  });
}

void EpisodeWriter::AddEvent(const Event& event) {
  impl_->RequireOpen("AddEvent");
  impl_->Try("write an event", [&] {
    impl_->insert_event.Run(event.tick, EventTypeName(event.type), NullIfZero(event.object),
                            NullIfZero(event.other));
  });
}

void EpisodeWriter::AddCommand(const CommandRow& command) {
  impl_->RequireOpen("AddCommand");
  impl_->Try("write the command log", [&] {
    impl_->put_command.Run(command.seq, command.tick, command.action, command.command, command.end_tick,
                           NullIfEmpty(command.outcome));
  });
}

std::expected<void, StoreError> EpisodeWriter::Commit(Tick through) {
  return impl_->CommitThrough(through, false);
}

std::expected<void, StoreError> EpisodeWriter::Finish(Tick through) {
  if (auto committed = impl_->CommitThrough(through, true); !committed) return committed;
  impl_->finished = true;
  // Fold the WAL into the file and leave WAL mode, so a finished episode is one plain file.
  // Both need the file to ourselves. If they fail (a reader is attached) the episode is
  // still committed and finished, and stays a WAL-mode file that reads the same.
  try {
    impl_->db.Pragma("wal_checkpoint(TRUNCATE)");
    impl_->db.Pragma("journal_mode = DELETE");
  } catch (const SqliteError&) {
  }
  return {};
}

}  // namespace simrip
