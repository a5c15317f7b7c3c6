// SimRip — EpisodeReader: answers from one episode file, read-only, while it may still grow.
#include <string>

#include "database/database.hpp"
#include "schema/episode_store.hpp"
#include "schema/file_probe.hpp"
#include "schema/input_chunk.hpp"
#include "schema/migrations.hpp"
#include "database/statement.hpp"
#include "schema/store_errors.hpp"

namespace simrip {
namespace {

// Room for the upper levels of every b-tree and a working set of leaves; SQLite's default
// (2 MB) makes random lookups in an hour-long episode go to the file for most leaves.
constexpr std::int64_t kCacheKiB = 16 * 1024;

constexpr const char* kMetaColumns = R"(
SELECT episode_id, scenario, seed, software_version, started_at, dt_ns, keyframe_period,
       track_period, model, )";

constexpr const char* kSummaryColumns = R"(
SELECT episode_id, scenario, seed, started_at, dt_ns, latest_tick, finished,
       (SELECT count(*) FROM objects), )";

// The first schema version with episode.scene and episode.scene_file.
constexpr std::int64_t kSceneVersion = 2;

// The first schema version with the command log.
constexpr std::int64_t kCommandsVersion = 3;

constexpr const char* kSelectCommands =
    "SELECT seq, tick, action, command, end_tick, outcome FROM commands ORDER BY seq";

constexpr const char* kSelectProgress = "SELECT latest_tick, finished FROM episode";

constexpr const char* kKeyframeAtOrBefore =
    "SELECT tick, state FROM keyframes WHERE tick <= ?1 ORDER BY tick DESC LIMIT 1";

// From the chunk holding ?1 (or the first one after it) through the chunk holding ?2.
constexpr const char* kSelectChunks = R"(
SELECT first_tick, tick_count, records FROM input_chunks
WHERE first_tick >= coalesce((SELECT max(first_tick) FROM input_chunks WHERE first_tick <= ?1), ?1)
  AND first_tick <= ?2
ORDER BY first_tick)";

constexpr const char* kObjectColumns = R"(
SELECT id, shape, radius_m, size_x_m, size_y_m, size_z_m, color_name, color_r, color_g, color_b,
       mass_kg, first_tick
FROM objects)";

constexpr const char* kTrackColumns =
    "SELECT object_id, tick, x_um, y_um, z_um, vx_um_s, vy_um_s, vz_um_s, status, unseen_ticks "
    "FROM track ";

constexpr const char* kSelectEvents = R"(
SELECT tick, type, object_id, other_id FROM events
WHERE tick BETWEEN ?1 AND ?2
  AND (?3 IS NULL OR type = ?3)
  AND (?4 IS NULL OR object_id = ?4 OR other_id = ?4)
ORDER BY tick, rowid
LIMIT ?5)";

std::string Sql(const char* head, const char* tail) { return std::string(head) + tail; }

//! `head` followed by the scene columns `columns`, or NULLs in a file older than them.
std::string WithScene(const char* head, const char* columns, std::int64_t version) {
  std::string sql(head);
  sql += version >= kSceneVersion ? columns : "NULL";
  sql += " FROM episode";
  return sql;
}

StoreError Error(StoreError::Code code, const std::filesystem::path& path, const std::string& why) {
  return StoreError{code, path.string() + ": " + why};
}

Bytes Copy(std::span<const std::uint8_t> bytes) { return Bytes(bytes.begin(), bytes.end()); }

std::int64_t FileBytesWithWal(const std::filesystem::path& path) {
  std::int64_t total = 0;
  for (const char* suffix : {"", "-wal"}) {
    std::filesystem::path file = path;
    file += suffix;
    std::error_code missing;
    const auto size = std::filesystem::file_size(file, missing);
    if (!missing) total += static_cast<std::int64_t>(size);
  }
  return total;
}

//! A file opened read-only that says it is an episode this build reads.
struct EpisodeFile {
  Database db;
  std::int64_t version;  //!< its schema version, PRAGMA user_version
};

//! Opens `path` and checks its identity and version; throws SqliteError, naming the step in
//! `doing`.
std::expected<EpisodeFile, StoreError> OpenEpisodeFile(const std::filesystem::path& path, std::string& doing) {
  if (auto error = ProbeEpisodeFile(path)) return std::unexpected(*error);
  doing = "open";
  Database db(path, SQLITE_OPEN_READONLY);
  doing = "read the file header";
  if (std::stoll(db.Pragma("application_id")) != kApplicationId) {
    return std::unexpected(Error(StoreError::Code::kNotAnEpisode, path,
                                 "an SQLite file without SimRip's tables, not an episode"));
  }
  const std::int64_t version = std::stoll(db.Pragma("user_version"));
  if (auto newer = CheckVersion(path, version)) return std::unexpected(*newer);
  if (version < 1) {
    return std::unexpected(Error(StoreError::Code::kNotAnEpisode, path,
                                 "a SimRip file with no schema yet, not an episode"));
  }
  return EpisodeFile{std::move(db), version};
}

StoreError OpenFailure(const SqliteError& error, const std::filesystem::path& path, std::string_view doing) {
  StoreError store_error = ToStoreError(error, path, doing);
  // Tables missing from a file that says it is an episode: damage, not an I/O fault.
  if ((error.code & 0xff) == SQLITE_ERROR) store_error.code = StoreError::Code::kCorrupt;
  return store_error;
}

StoreError EmptyEpisodeTable(const std::filesystem::path& path) {
  return Error(StoreError::Code::kCorrupt, path, "the episode table is empty; restore the file from a copy");
}

}  // namespace

struct EpisodeReader::Impl {
  Impl(const std::filesystem::path& file, Database opened, std::int64_t schema_version)
      : path(file), db(std::move(opened)), version(schema_version) {}

  //! Runs `work`, turning an SQLite failure into StoreFailure naming the file.
  template <typename Work>
  auto Read(std::string_view doing, Work&& work) {
    try {
      return work();
    } catch (const SqliteError& error) {
      throw StoreFailure(ToStoreError(error, path, doing).message);
    }
  }

  //! The latest committed tick and the finished flag, as committed now.
  std::pair<Tick, bool> Progress() {
    return Read("read the latest tick", [&] {
      std::pair<Tick, bool> progress;
      {
        auto row = select_progress.Query();
        if (!row.Next()) Damaged("the episode table is empty");
        progress = {row.Int(0), row.Int(1) != 0};
      }
      if (progress.second) HoldSnapshot();
      return progress;
    });
  }

  //! A finished episode never changes again: one read transaction held for the reader's life
  //! spares every query taking and dropping the file lock and rechecking the file, which is
  //! most of a lookup's cost.
  void HoldSnapshot() {
    if (holding_snapshot) return;
    begin_snapshot.Run();
    select_progress.Query().Next();  // BEGIN is deferred: the first read takes the snapshot
    holding_snapshot = true;
  }

  [[noreturn]] void Damaged(const std::string& what) const {
    throw StoreFailure(path.string() + ": damaged episode: " + what);
  }

  ObjectRow ReadObject(const Cursor& row) const {
    ObjectRow object;
    object.id = static_cast<ObjectId>(row.Int(0));
    const std::string shape = row.Text(1);
    const auto parsed = ParseShape(shape);
    if (!parsed) Damaged("object o" + std::to_string(object.id) + " has shape '" + shape + "'");
    ObjectProperties& p = object.properties;
    p.shape = *parsed;
    p.radius = row.Real(2);
    p.size = {row.Real(3), row.Real(4), row.Real(5)};
    p.color.name = row.Text(6);
    p.color.rgb = {static_cast<std::uint8_t>(row.Int(7)), static_cast<std::uint8_t>(row.Int(8)),
                   static_cast<std::uint8_t>(row.Int(9))};
    p.mass = row.Real(10);
    object.first_tick = row.Int(11);
    return object;
  }

  TrackRow ReadTrack(const Cursor& row) const {
    TrackRow track;
    track.id = static_cast<ObjectId>(row.Int(0));
    track.tick = row.Int(1);
    track.position_um = {row.Int(2), row.Int(3), row.Int(4)};
    track.velocity_um_s = {row.Int(5), row.Int(6), row.Int(7)};
    const std::int64_t status = row.Int(8);
    if (status < 0 || status > static_cast<std::int64_t>(ObjectStatus::kGone)) {
      Damaged("track status " + std::to_string(status) + " at tick " + std::to_string(track.tick));
    }
    track.status = static_cast<ObjectStatus>(status);
    track.last_seen = track.tick - row.Int(9);
    return track;
  }

  std::filesystem::path path;
  Database db;
  std::int64_t version;  //!< the file's schema version
  Statement select_progress{db, kSelectProgress};
  Statement keyframe_at_or_before{db, kKeyframeAtOrBefore};
  Statement select_chunks{db, kSelectChunks};
  Statement select_objects{db, Sql(kObjectColumns, " ORDER BY id")};
  Statement select_object{db, Sql(kObjectColumns, " WHERE id = ?1")};
  Statement track_at_or_before{
      db, Sql(kTrackColumns, "WHERE object_id = ?1 AND tick <= ?2 ORDER BY tick DESC LIMIT 1")};
  Statement track_range{
      db, Sql(kTrackColumns, "WHERE object_id = ?1 AND tick BETWEEN ?2 AND ?3 ORDER BY tick")};
  Statement select_events{db, kSelectEvents};
  Statement begin_snapshot{db, "BEGIN"};
  EpisodeMeta meta;
  bool holding_snapshot = false;
};

EpisodeReader::EpisodeReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EpisodeReader::~EpisodeReader() = default;

std::expected<std::unique_ptr<EpisodeReader>, StoreError> EpisodeReader::Open(
    const std::filesystem::path& path) {
  std::string doing = "open";
  try {
    auto file = OpenEpisodeFile(path, doing);
    if (!file) return std::unexpected(file.error());
    file->db.SetPragma("cache_size", -kCacheKiB);

    // The file claims to be an episode: from here on, anything missing means damage.
    doing = "read the episode's tables";
    EpisodeMeta meta;
    {
      Statement select_meta(file->db, WithScene(kMetaColumns, "scene, scene_file", file->version),
                            Statement::kOnce);
      auto row = select_meta.Query();
      if (!row.Next()) return std::unexpected(EmptyEpisodeTable(path));
      meta.episode_id = row.Text(0);
      meta.scenario = row.Text(1);
      meta.seed = static_cast<std::uint64_t>(row.Int(2));
      meta.software_version = row.Text(3);
      meta.started_at = row.Text(4);
      meta.dt_ns = row.Int(5);
      meta.keyframe_period = row.Int(6);
      meta.track_period = row.Int(7);
      meta.model = Copy(row.Blob(8));
      meta.scene = row.Text(9);
      meta.scene_file = row.Text(10);
    }
    auto impl = std::make_unique<Impl>(path, std::move(file->db), file->version);
    impl->meta = std::move(meta);
    impl->Progress();
    return std::unique_ptr<EpisodeReader>(new EpisodeReader(std::move(impl)));
  } catch (const SqliteError& error) {
    return std::unexpected(OpenFailure(error, path, doing));
  }
}

std::expected<EpisodeSummary, StoreError> SummarizeEpisode(const std::filesystem::path& path) {
  std::string doing = "open";
  try {
    auto file = OpenEpisodeFile(path, doing);
    if (!file) return std::unexpected(file.error());
    doing = "read the episode's tables";
    // One statement, so the row and the object count come from one committed state.
    Statement select(file->db, WithScene(kSummaryColumns, "scene_file", file->version), Statement::kOnce);
    auto row = select.Query();
    if (!row.Next()) return std::unexpected(EmptyEpisodeTable(path));
    EpisodeSummary summary;
    summary.episode_id = row.Text(0);
    summary.scenario = row.Text(1);
    summary.seed = static_cast<std::uint64_t>(row.Int(2));
    summary.started_at = row.Text(3);
    summary.dt_ns = row.Int(4);
    summary.latest_tick = row.Int(5);
    summary.finished = row.Int(6) != 0;
    summary.object_count = row.Int(7);
    summary.scene_file = row.Text(8);
    summary.size_bytes = FileBytesWithWal(path);
    return summary;
  } catch (const SqliteError& error) {
    return std::unexpected(OpenFailure(error, path, doing));
  }
}

const EpisodeMeta& EpisodeReader::meta() const { return impl_->meta; }

Tick EpisodeReader::LatestTick() { return impl_->Progress().first; }

bool EpisodeReader::Finished() { return impl_->Progress().second; }

std::int64_t EpisodeReader::SizeBytes() { return FileBytesWithWal(impl_->path); }

std::optional<std::pair<Tick, Bytes>> EpisodeReader::KeyframeAtOrBefore(Tick tick) {
  return impl_->Read("read a keyframe", [&]() -> std::optional<std::pair<Tick, Bytes>> {
    auto row = impl_->keyframe_at_or_before.Query(tick);
    if (!row.Next()) return std::nullopt;
    return std::pair(row.Int(0), Copy(row.Blob(1)));
  });
}

std::vector<Bytes> EpisodeReader::Inputs(Tick first, Tick last) {
  return impl_->Read("read the input log", [&] {
    std::vector<Bytes> inputs;
    if (last < first) return inputs;
    auto row = impl_->select_chunks.Query(first, last);
    while (row.Next()) {
      const Tick chunk_first = row.Int(0);
      const auto records = SplitRecords(row.Blob(2), row.Int(1));
      if (!records) impl_->Damaged("input chunk at tick " + std::to_string(chunk_first));
      for (std::size_t i = 0; i < records->size(); ++i) {
        const Tick tick = chunk_first + static_cast<Tick>(i);
        if (tick < first) continue;
        // A gap (nothing committed there) ends the run: inputs[i] must be tick first + i.
        if (tick > last || tick != first + static_cast<Tick>(inputs.size())) return inputs;
        inputs.push_back(Copy((*records)[i]));
      }
    }
    return inputs;
  });
}

std::vector<ObjectRow> EpisodeReader::Objects() {
  return impl_->Read("read the objects", [&] {
    std::vector<ObjectRow> objects;
    auto row = impl_->select_objects.Query();
    while (row.Next()) objects.push_back(impl_->ReadObject(row));
    return objects;
  });
}

std::optional<ObjectRow> EpisodeReader::Object(ObjectId id) {
  return impl_->Read("read an object", [&]() -> std::optional<ObjectRow> {
    auto row = impl_->select_object.Query(id);
    if (!row.Next()) return std::nullopt;
    return impl_->ReadObject(row);
  });
}

std::optional<TrackRow> EpisodeReader::TrackAtOrBefore(ObjectId id, Tick tick) {
  return impl_->Read("read the track", [&]() -> std::optional<TrackRow> {
    auto row = impl_->track_at_or_before.Query(id, tick);
    if (!row.Next()) return std::nullopt;
    return impl_->ReadTrack(row);
  });
}

std::vector<TrackRow> EpisodeReader::Track(ObjectId id, Tick from, Tick to) {
  return impl_->Read("read the track", [&] {
    std::vector<TrackRow> rows;
    auto row = impl_->track_range.Query(id, from, to);
    while (row.Next()) rows.push_back(impl_->ReadTrack(row));
    return rows;
  });
}

std::vector<Event> EpisodeReader::Events(Tick from, Tick to, std::optional<EventType> type,
                                         std::optional<ObjectId> object, std::optional<std::int64_t> limit) {
  return impl_->Read("read the events", [&] {
    std::vector<Event> events;
    std::optional<std::string_view> type_name;
    if (type) type_name = EventTypeName(*type);
    // SQLite's LIMIT -1 is no limit.
    auto row = impl_->select_events.Query(from, to, type_name, object, limit.value_or(-1));
    while (row.Next()) {
      const std::string name = row.Text(1);
      const auto parsed = ParseEventType(name);
      if (!parsed) impl_->Damaged("event type '" + name + "'");
      events.push_back(Event{row.Int(0), *parsed, static_cast<ObjectId>(row.Int(2)),
                             static_cast<ObjectId>(row.Int(3))});
    }
    return events;
  });
}

std::vector<CommandRow> EpisodeReader::Commands() {
  if (impl_->version < kCommandsVersion) return {};
  return impl_->Read("read the command log", [&] {
    std::vector<CommandRow> commands;
    Statement select(impl_->db, kSelectCommands, Statement::kOnce);
    auto row = select.Query();
    while (row.Next()) {
      CommandRow command{row.Int(0), row.Int(1), row.Text(2), row.Text(3), std::nullopt, row.Text(5)};
      if (!row.IsNull(4)) command.end_tick = row.Int(4);
      commands.push_back(std::move(command));
    }
    return commands;
  });
}

}  // namespace simrip
