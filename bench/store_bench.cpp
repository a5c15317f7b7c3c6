// SimRip — benchmarks for the episode store: write throughput against bare SQLite, and the
// lookups a query makes (latest keyframe / track row at or before a tick) on an hour of data.
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "schema/episode_store.hpp"

namespace simrip {
namespace {

// The recording rates the design budgets for: 100 ticks/s, a 60-byte input every tick, a
// 5 KB keyframe every 50 ticks, 20 track rows every 10 ticks, a commit every 100 ticks.
constexpr std::size_t kInputBytes = 60;
constexpr std::size_t kKeyframeBytes = 5000;
constexpr Tick kKeyframePeriod = 50;
constexpr Tick kTrackPeriod = 10;
constexpr ObjectId kObjects = 20;
constexpr Tick kCommitPeriod = 100;
constexpr Tick kHourTicks = 360'000;

std::filesystem::path FreshPath(const std::string& name) {
  static std::atomic<int> counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("simrip-store-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / (name + "-" + std::to_string(counter++) + ".sqlite");
}

void RemoveEpisode(const std::filesystem::path& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::path file = path;
    file += suffix;
    std::filesystem::remove(file);
  }
  std::error_code not_empty;  // the directory goes with the last episode in it
  std::filesystem::remove(path.parent_path(), not_empty);
}

Bytes Filled(std::size_t size, Tick tick) { return Bytes(size, static_cast<std::uint8_t>(tick)); }

TrackRow Sample(ObjectId id, Tick tick) {
  TrackRow row;
  row.id = id;
  row.tick = tick;
  row.position_um = {static_cast<std::int64_t>(id) * 20'000 + tick % 1000, -300'000 + tick % 777,
                     25'000};
  row.velocity_um_s = {tick % 50 - 25, 10, 0};
  row.last_seen = tick - tick % 10;
  return row;
}

void Check(int rc, sqlite3* db) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
    throw std::runtime_error(sqlite3_errmsg(db));
  }
}

void ReportSize(benchmark::State& state, const std::filesystem::path& path, Tick ticks) {
  std::int64_t bytes = 0;
  for (const char* suffix : {"", "-wal"}) {
    std::filesystem::path file = path;
    file += suffix;
    std::error_code missing;
    const auto size = std::filesystem::file_size(file, missing);
    if (!missing) bytes += static_cast<std::int64_t>(size);
  }
  state.SetItemsProcessed(ticks);  // items/s = ticks/s
  state.counters["bytes_per_tick"] = static_cast<double>(bytes) / static_cast<double>(ticks);
  state.counters["MB_per_hour"] =
      static_cast<double>(bytes) / static_cast<double>(ticks) * kHourTicks / 1e6;
}

// (a) The ceiling: the same bytes through bare sqlite3 calls, a row per input, WAL,
// synchronous=NORMAL, one transaction per 100 ticks.
void BM_RawSqliteWrite(benchmark::State& state) {
  const auto path = FreshPath("raw");
  sqlite3* db = nullptr;
  Check(sqlite3_open(path.c_str(), &db), db);
  Check(sqlite3_exec(db,
                     "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;"
                     "CREATE TABLE keyframes (tick INTEGER PRIMARY KEY, state BLOB);"
                     "CREATE TABLE inputs (tick INTEGER PRIMARY KEY, input BLOB);"
                     "CREATE TABLE track (object_id INTEGER, tick INTEGER, x_um, y_um, z_um,"
                     " vx_um_s, vy_um_s, vz_um_s, status, unseen_ticks,"
                     " PRIMARY KEY (object_id, tick))"
                     " WITHOUT ROWID;",
                     nullptr, nullptr, nullptr),
        db);
  auto prepare = [&](const char* sql) {
    sqlite3_stmt* statement = nullptr;
    Check(sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &statement, nullptr), db);
    return statement;
  };
  sqlite3_stmt* begin = prepare("BEGIN");
  sqlite3_stmt* commit = prepare("COMMIT");
  sqlite3_stmt* keyframe = prepare("INSERT INTO keyframes VALUES (?1, ?2)");
  sqlite3_stmt* input = prepare("INSERT INTO inputs VALUES (?1, ?2)");
  sqlite3_stmt* track =
      prepare("INSERT INTO track VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  auto run = [&](sqlite3_stmt* statement) {
    Check(sqlite3_step(statement), db);
    sqlite3_reset(statement);
  };

  Tick tick = 0;
  run(begin);
  for (auto _ : state) {
    ++tick;
    const Bytes in = Filled(kInputBytes, tick);
    sqlite3_bind_int64(input, 1, tick);
    sqlite3_bind_blob(input, 2, in.data(), static_cast<int>(in.size()), SQLITE_STATIC);
    run(input);
    if (tick % kKeyframePeriod == 0) {
      const Bytes frame = Filled(kKeyframeBytes, tick);
      sqlite3_bind_int64(keyframe, 1, tick);
      sqlite3_bind_blob(keyframe, 2, frame.data(), static_cast<int>(frame.size()), SQLITE_STATIC);
      run(keyframe);
    }
    if (tick % kTrackPeriod == 0) {
      for (ObjectId id = 1; id <= kObjects; ++id) {
        const TrackRow row = Sample(id, tick);
        sqlite3_bind_int64(track, 1, row.id);
        sqlite3_bind_int64(track, 2, row.tick);
        for (int i = 0; i < 3; ++i) {
          sqlite3_bind_int64(track, 3 + i, row.position_um[i]);
          sqlite3_bind_int64(track, 6 + i, row.velocity_um_s[i]);
        }
        sqlite3_bind_int64(track, 9, static_cast<int>(row.status));
        sqlite3_bind_int64(track, 10, row.tick - row.last_seen);
        run(track);
      }
    }
    if (tick % kCommitPeriod == 0) {
      run(commit);
      run(begin);
    }
  }
  run(commit);
  // Sizes compare the data, not how much of it still sits in the WAL.
  Check(sqlite3_exec(db, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr), db);
  ReportSize(state, path, tick);
  for (sqlite3_stmt* statement : {begin, commit, keyframe, input, track}) {
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  RemoveEpisode(path);
}
BENCHMARK(BM_RawSqliteWrite)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

EpisodeMeta BenchMeta() {
  EpisodeMeta meta;
  meta.episode_id = "bench";
  meta.scenario = "bench";
  meta.keyframe_period = kKeyframePeriod;
  meta.model = Bytes(2000, 1);
  return meta;
}

void WriteTick(EpisodeWriter& writer, Tick tick) {
  writer.AddInput(tick, Filled(kInputBytes, tick));
  if (tick % kKeyframePeriod == 0) writer.AddKeyframe(tick, Filled(kKeyframeBytes, tick));
  if (tick % kTrackPeriod == 0) {
    for (ObjectId id = 1; id <= kObjects; ++id) writer.AddTrack(Sample(id, tick));
  }
  if (tick % kCommitPeriod == 0 && !writer.Commit(tick)) throw std::runtime_error("commit failed");
}

// (b) The same rates through EpisodeWriter (inputs chunked, 100 ticks a row).
void BM_EpisodeWriterWrite(benchmark::State& state) {
  const auto path = FreshPath("store");
  auto writer = EpisodeWriter::Create(path, BenchMeta());
  if (!writer) throw std::runtime_error(writer.error().message);
  Tick tick = 0;
  for (auto _ : state) WriteTick(**writer, ++tick);
  if (!(*writer)->Finish(tick)) throw std::runtime_error("finish failed");
  ReportSize(state, path, tick);
  writer->reset();
  RemoveEpisode(path);
}
BENCHMARK(BM_EpisodeWriterWrite)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

//! An hour of recording (360 000 ticks), written once and shared by the lookup benchmarks,
//! finished (the reader holds one snapshot) and as a live file (a snapshot per query).
class HourEpisode {
 public:
  static HourEpisode& Get() {
    static HourEpisode episode;
    return episode;
  }
  EpisodeReader& finished() { return *finished_; }
  EpisodeReader& live() { return *live_; }
  ~HourEpisode() {
    finished_.reset();
    live_.reset();
    RemoveEpisode(path_);
    RemoveEpisode(live_path_);
  }

 private:
  HourEpisode() : path_(FreshPath("hour")), live_path_(FreshPath("hour-live")) {
    {
      auto writer = EpisodeWriter::Create(path_, BenchMeta());
      if (!writer) throw std::runtime_error(writer.error().message);
      for (Tick tick = 1; tick <= kHourTicks; ++tick) WriteTick(**writer, tick);
      if (!(*writer)->Finish(kHourTicks)) throw std::runtime_error("finish failed");
    }
    // The same data as a recording still in progress: WAL mode, not finished.
    std::filesystem::copy_file(path_, live_path_);
    sqlite3* db = nullptr;
    Check(sqlite3_open(live_path_.c_str(), &db), db);
    Check(sqlite3_exec(db, "PRAGMA journal_mode = WAL; UPDATE episode SET finished = 0", nullptr,
                       nullptr, nullptr),
          db);
    sqlite3_close(db);
    finished_ = Open(path_);
    live_ = Open(live_path_);
  }
  static std::unique_ptr<EpisodeReader> Open(const std::filesystem::path& path) {
    auto reader = EpisodeReader::Open(path);
    if (!reader) throw std::runtime_error(reader.error().message);
    return std::move(*reader);
  }
  std::filesystem::path path_;
  std::filesystem::path live_path_;
  std::unique_ptr<EpisodeReader> finished_;
  std::unique_ptr<EpisodeReader> live_;
};

// (c) Latest track row at or before a random tick, for a random object.
void TrackLookups(benchmark::State& state, EpisodeReader& reader) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<Tick> ticks(1, kHourTicks);
  std::uniform_int_distribution<ObjectId> objects(1, kObjects);
  for (auto _ : state) benchmark::DoNotOptimize(reader.TrackAtOrBefore(objects(random), ticks(random)));
  state.counters["file_bytes"] = static_cast<double>(reader.SizeBytes());
}
void BM_TrackAtOrBefore(benchmark::State& state) {
  TrackLookups(state, HourEpisode::Get().finished());
}
BENCHMARK(BM_TrackAtOrBefore)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();
void BM_TrackAtOrBeforeLive(benchmark::State& state) {
  TrackLookups(state, HourEpisode::Get().live());
}
BENCHMARK(BM_TrackAtOrBeforeLive)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

// (c) Latest keyframe at or before a random tick: the start of every reconstruction.
void BM_KeyframeAtOrBefore(benchmark::State& state) {
  EpisodeReader& reader = HourEpisode::Get().finished();
  std::mt19937_64 random(11);
  std::uniform_int_distribution<Tick> ticks(1, kHourTicks);
  for (auto _ : state) benchmark::DoNotOptimize(reader.KeyframeAtOrBefore(ticks(random)));
}
BENCHMARK(BM_KeyframeAtOrBefore)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

// The rest of a reconstruction's reads: the inputs from a keyframe up to a random tick.
void BM_InputsSinceKeyframe(benchmark::State& state) {
  EpisodeReader& reader = HourEpisode::Get().finished();
  std::mt19937_64 random(13);
  std::uniform_int_distribution<Tick> ticks(1, kHourTicks);
  for (auto _ : state) {
    const Tick tick = ticks(random);
    const Tick keyframe = tick / kKeyframePeriod * kKeyframePeriod;
    benchmark::DoNotOptimize(reader.Inputs(keyframe + 1, tick));
  }
}
BENCHMARK(BM_InputsSinceKeyframe)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
