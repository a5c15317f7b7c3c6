// SimRip — tests for EpisodeReader: opening every kind of file, lookups, and reading live files.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "episode_fixtures.hpp"
#include "schema/episode_store.hpp"
#include "schema/migrations.hpp"
#include "database/statement.hpp"

namespace simrip {
namespace {

using Code = StoreError::Code;
using testing::MustCreate;
using testing::MustOpen;
using testing::SampleInput;
using testing::SampleMeta;
using testing::SampleObject;
using testing::SampleState;
using testing::SampleTrack;


//! Adds ticks first..last as a recorder would: an input every tick, a keyframe every 50,
//! track rows for objects 1..3 every 10, a few events.
void Record(EpisodeWriter& writer, Tick first, Tick last) {
  for (Tick tick = first; tick <= last; ++tick) {
    writer.AddInput(tick, SampleInput(tick));
    if (tick % 50 == 0) writer.AddKeyframe(tick, SampleState(tick));
    if (tick % 10 == 0) {
      for (ObjectId id = 1; id <= 3; ++id) writer.AddTrack(SampleTrack(id, tick));
    }
    if (tick % 25 == 0) writer.AddEvent({tick, EventType::kStartedMoving, 1, 0});
  }
}

//! A finished episode of 1000 ticks with objects 1..3 and a keyframe at tick 0.
void MakeEpisode(const std::filesystem::path& path) {
  auto writer = MustCreate(path);
  for (ObjectId id = 1; id <= 3; ++id) writer->AddObject(SampleObject(id));
  writer->AddKeyframe(0, SampleState(0));
  Record(*writer, 1, 1000);
  if (!writer->Finish(1000)) throw std::runtime_error("finish failed");
}

//! A file as SimRip wrote it at schema version 1: only the first migration, and its episode row.
void MakeVersion1Episode(const std::filesystem::path& path) {
  Database db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.Exec(std::string(Migrations()[0].sql).c_str());
  db.SetPragma("user_version", 1);
  const EpisodeMeta meta = SampleMeta();
  Statement(db, R"(
    INSERT INTO episode (singleton, episode_id, scenario, seed, software_version, started_at, dt_ns,
                         keyframe_period, track_period, model, latest_tick, finished)
    VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 40, 1))", Statement::kOnce)
      .Run(meta.episode_id, meta.scenario, meta.seed, meta.software_version, meta.started_at, meta.dt_ns,
           meta.keyframe_period, meta.track_period, meta.model);
  Statement(db, "INSERT INTO objects VALUES (1, 'ball', 0.03, 0, 0, 0, 'blue', 0, 0, 255, 0.2, 0)", Statement::kOnce)
      .Run();
}

Code OpenError(const std::filesystem::path& path, std::string* message = nullptr) {
  const auto reader = EpisodeReader::Open(path);
  if (reader) throw std::runtime_error("opened " + path.string());
  if (message) *message = reader.error().message;
  return reader.error().code;
}

TEST(EpisodeReaderTest, MissingFileIsNotFound) {
  testing::TempFolder dir;
  std::string message;
  EXPECT_EQ(OpenError(dir / "nope.sqlite", &message), Code::kNotFound);
  EXPECT_NE(message.find("nope.sqlite"), std::string::npos);
}

TEST(EpisodeReaderTest, OtherFilesAreNotEpisodes) {
  testing::TempFolder dir;
  std::ofstream(dir / "notes.txt") << "not a database at all, but long enough to look at...\n";
  EXPECT_EQ(OpenError(dir / "notes.txt"), Code::kNotAnEpisode);
  {
    Database other(dir / "other.sqlite", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    other.Exec("CREATE TABLE track (x); INSERT INTO track VALUES (1)");
    Database bare(dir / "bare.sqlite", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    bare.SetPragma("user_version", 1);  // a page, no tables
  }
  std::string message;
  EXPECT_EQ(OpenError(dir / "other.sqlite", &message), Code::kNotAnEpisode);
  EXPECT_NE(message.find("other.sqlite"), std::string::npos);
  EXPECT_EQ(OpenError(dir / "bare.sqlite"), Code::kNotAnEpisode);
}

TEST(EpisodeReaderTest, OpensAVersion1FileAsHavingNoScene) {
  testing::TempFolder dir;
  const auto path = dir / "v1.sqlite";
  MakeVersion1Episode(path);
  auto reader = MustOpen(path);
  EXPECT_EQ(reader->meta().episode_id, SampleMeta().episode_id);
  EXPECT_EQ(reader->meta().model, SampleMeta().model);
  EXPECT_TRUE(reader->meta().scene.empty());
  EXPECT_TRUE(reader->meta().scene_file.empty());
  EXPECT_EQ(reader->LatestTick(), 40);
  EXPECT_EQ(reader->Objects().size(), 1u);
  EXPECT_TRUE(reader->Commands().empty()) << "a file older than the command log has none";

  const auto summary = SummarizeEpisode(path);
  ASSERT_TRUE(summary.has_value()) << summary.error().message;
  EXPECT_EQ(summary->episode_id, SampleMeta().episode_id);
  EXPECT_TRUE(summary->scene_file.empty());
  EXPECT_EQ(summary->latest_tick, 40);
  EXPECT_EQ(summary->object_count, 1);
}

TEST(EpisodeReaderTest, SummaryReadsTheEpisodeRowObjectCountAndSize) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  EpisodeMeta meta = SampleMeta();
  meta.scene = R"({"objects":[]})";
  meta.scene_file = "empty_table.json";
  {
    auto writer = EpisodeWriter::Create(path, meta);
    ASSERT_TRUE(writer.has_value()) << writer.error().message;
    for (ObjectId id = 1; id <= 3; ++id) (*writer)->AddObject(SampleObject(id));
    (*writer)->AddKeyframe(0, SampleState(0));
    Record(**writer, 1, 250);
    ASSERT_TRUE((*writer)->Finish(250).has_value());
  }
  const auto summary = SummarizeEpisode(path);
  ASSERT_TRUE(summary.has_value()) << summary.error().message;
  EXPECT_EQ(summary->episode_id, meta.episode_id);
  EXPECT_EQ(summary->scenario, meta.scenario);
  EXPECT_EQ(summary->scene_file, "empty_table.json");
  EXPECT_EQ(summary->seed, meta.seed);
  EXPECT_EQ(summary->started_at, meta.started_at);
  EXPECT_EQ(summary->dt_ns, meta.dt_ns);
  EXPECT_EQ(summary->latest_tick, 250);
  EXPECT_TRUE(summary->finished);
  EXPECT_EQ(summary->object_count, 3);
  EXPECT_EQ(summary->size_bytes, static_cast<std::int64_t>(std::filesystem::file_size(path)));
  EXPECT_EQ(summary->size_bytes, MustOpen(path)->SizeBytes());
}

TEST(EpisodeReaderTest, SummaryOfALiveFileShowsWhatIsCommitted) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  EXPECT_EQ(SummarizeEpisode(path).value().latest_tick, -1);
  writer->AddObject(SampleObject(1));
  writer->AddKeyframe(0, SampleState(0));
  Record(*writer, 1, 100);
  ASSERT_TRUE(writer->Commit(100).has_value());
  writer->AddObject(SampleObject(2));  // not committed: not counted
  const EpisodeSummary summary = SummarizeEpisode(path).value();
  EXPECT_EQ(summary.latest_tick, 100);
  EXPECT_FALSE(summary.finished);
  EXPECT_EQ(summary.object_count, 1);
  EXPECT_GT(summary.size_bytes, static_cast<std::int64_t>(std::filesystem::file_size(path)))
      << "the WAL counts too";
}

TEST(EpisodeReaderTest, SummaryFailsAsOpenDoes) {
  testing::TempFolder dir;
  std::ofstream(dir / "notes.txt") << "not a database at all, but long enough to look at...\n";
  MakeEpisode(dir / "future.sqlite");
  Database(dir / "future.sqlite", SQLITE_OPEN_READWRITE).SetPragma("user_version", 99);
  for (const char* name : {"nope.sqlite", "notes.txt", "future.sqlite"}) {
    const auto summary = SummarizeEpisode(dir / name);
    ASSERT_FALSE(summary.has_value()) << name;
    EXPECT_EQ(summary.error().code, OpenError(dir / name)) << name;
    EXPECT_NE(summary.error().message.find(name), std::string::npos) << summary.error().message;
  }
}

TEST(EpisodeReaderTest, NewerVersionIsRefusedWithBothVersions) {
  testing::TempFolder dir;
  const auto path = dir / "future.sqlite";
  MakeEpisode(path);
  Database(path, SQLITE_OPEN_READWRITE).SetPragma("user_version", 99);
  std::string message;
  EXPECT_EQ(OpenError(path, &message), Code::kNewerVersion);
  EXPECT_NE(message.find("future.sqlite"), std::string::npos) << message;
  EXPECT_NE(message.find("99"), std::string::npos) << message;
  EXPECT_NE(message.find("up to " + std::to_string(SupportedVersion())), std::string::npos)
      << message;
}

TEST(EpisodeReaderTest, TruncatedFilesAreCorrupt) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  MakeEpisode(path);
  const auto size = std::filesystem::file_size(path);
  for (std::size_t keep : {std::size_t{3000}, size / 2, size / 2 / 4096 * 4096, size - 4096}) {
    testing::CopyPrefix(path, dir / "cut.sqlite", keep);
    EXPECT_EQ(OpenError(dir / "cut.sqlite"), Code::kCorrupt) << keep << " of " << size;
  }
}

TEST(EpisodeReaderTest, DamageFoundAfterOpenThrowsStoreFailure) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  MakeEpisode(path);
  std::vector<std::int64_t> pages;
  {
    Database db(path, SQLITE_OPEN_READONLY);
    Statement select(db, "SELECT pageno FROM dbstat WHERE name = 'input_chunks'");
    auto row = select.Query();
    while (row.Next()) pages.push_back(row.Int(0));
  }
  ASSERT_FALSE(pages.empty());
  {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::string garbage(4096, '\x5a');
    for (std::int64_t page : pages) {
      file.seekp((page - 1) * 4096);
      file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
    }
  }
  auto reader = MustOpen(path);  // the damage is past what opening looks at
  EXPECT_EQ(reader->Objects().size(), 3u);
  try {
    (void)reader->Inputs(1, 1000);
    FAIL() << "read inputs from garbage pages";
  } catch (const StoreFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("episode.sqlite"), std::string::npos);
  }
}

TEST(EpisodeReaderTest, LookupsFindTheLatestRowAtOrBefore) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  {
    auto writer = MustCreate(path);
    writer->AddKeyframe(50, SampleState(50));
    writer->AddKeyframe(100, SampleState(100));
    writer->AddTrack(SampleTrack(1, 20));
    writer->AddTrack(SampleTrack(1, 30));
    writer->AddTrack(SampleTrack(2, 5));
    writer->AddTrack(SampleTrack(3, 40));
    ASSERT_TRUE(writer->Commit(100).has_value());
  }
  auto reader = MustOpen(path);
  EXPECT_FALSE(reader->KeyframeAtOrBefore(49).has_value());
  EXPECT_EQ(reader->KeyframeAtOrBefore(50)->first, 50);
  EXPECT_EQ(reader->KeyframeAtOrBefore(99)->first, 50);
  EXPECT_EQ(reader->KeyframeAtOrBefore(99)->second, SampleState(50));
  EXPECT_EQ(reader->KeyframeAtOrBefore(100'000)->first, 100);

  EXPECT_FALSE(reader->TrackAtOrBefore(1, 19).has_value());
  EXPECT_EQ(*reader->TrackAtOrBefore(1, 20), SampleTrack(1, 20));
  EXPECT_EQ(*reader->TrackAtOrBefore(1, 29), SampleTrack(1, 20));
  EXPECT_EQ(*reader->TrackAtOrBefore(1, 1000), SampleTrack(1, 30));
  // Neighbouring objects' rows never stand in: 2 ends before 1's ticks, 3 starts after.
  EXPECT_EQ(*reader->TrackAtOrBefore(2, 1000), SampleTrack(2, 5));
  EXPECT_FALSE(reader->TrackAtOrBefore(3, 39).has_value());
  EXPECT_FALSE(reader->TrackAtOrBefore(4, 1000).has_value());
  EXPECT_EQ(reader->Track(1, 21, 30), std::vector<TrackRow>{SampleTrack(1, 30)});
  EXPECT_TRUE(reader->Track(1, 31, 1000).empty());
}

TEST(EpisodeReaderTest, EventsFilterByRangeTypeAndEitherObject) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  const std::vector<Event> events = {{10, EventType::kAppeared, 1, 0},
                                     {20, EventType::kCollided, 2, 1},
                                     {20, EventType::kCollided, 3, 2},
                                     {30, EventType::kUserMoved, 0, 0},
                                     {40, EventType::kLeftView, 1, 0}};
  {
    auto writer = MustCreate(path);
    for (const Event& event : events) writer->AddEvent(event);
    ASSERT_TRUE(writer->Commit(40).has_value());
  }
  auto reader = MustOpen(path);
  EXPECT_EQ(reader->Events(0, 100), events);
  EXPECT_EQ(reader->Events(20, 30), std::vector<Event>(events.begin() + 1, events.begin() + 4));
  EXPECT_EQ(reader->Events(0, 100, EventType::kCollided),
            std::vector<Event>(events.begin() + 1, events.begin() + 3));
  EXPECT_EQ(reader->Events(0, 100, std::nullopt, 1),
            (std::vector<Event>{events[0], events[1], events[4]}));
  EXPECT_EQ(reader->Events(0, 100, EventType::kCollided, 3), std::vector<Event>{events[2]});
  EXPECT_TRUE(reader->Events(0, 100, EventType::kOccluded).empty());
  EXPECT_TRUE(reader->Events(41, 100).empty());
  // A limit keeps the first ones in order, so a caller can tell "more than N" without reading all.
  EXPECT_EQ(reader->Events(0, 100, std::nullopt, std::nullopt, 2), std::vector<Event>(events.begin(), events.begin() + 2));
  EXPECT_EQ(reader->Events(0, 100, std::nullopt, 1, 2), (std::vector<Event>{events[0], events[1]}));
  EXPECT_EQ(reader->Events(0, 100, std::nullopt, std::nullopt, 99), events);
}

TEST(EpisodeReaderTest, SeesEachCommitWhileTheWriterGoesOn) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  auto reader = MustOpen(path);
  EXPECT_EQ(reader->meta().episode_id, SampleMeta().episode_id);
  EXPECT_EQ(reader->LatestTick(), -1) << "nothing is committed before the first Commit";
  writer->AddObject(SampleObject(1));
  writer->AddKeyframe(0, SampleState(0));
  EXPECT_FALSE(reader->KeyframeAtOrBefore(0).has_value());
  ASSERT_TRUE(writer->Commit(0).has_value());
  EXPECT_EQ(reader->LatestTick(), 0);
  EXPECT_EQ(reader->KeyframeAtOrBefore(0)->second, SampleState(0));
  for (Tick through = 100; through <= 500; through += 100) {
    Record(*writer, through - 99, through);
    // Added but not committed: the reader still sees the previous commit.
    EXPECT_EQ(reader->LatestTick(), through - 100);
    EXPECT_EQ(reader->Inputs(1, 1000).size(), static_cast<std::size_t>(through - 100));
    ASSERT_TRUE(writer->Commit(through).has_value());
    EXPECT_EQ(reader->LatestTick(), through);
    EXPECT_EQ(reader->Inputs(1, 1000).size(), static_cast<std::size_t>(through));
    EXPECT_EQ(reader->TrackAtOrBefore(2, 100'000)->tick, through);
    EXPECT_EQ(reader->KeyframeAtOrBefore(100'000)->first, through);
  }
  EXPECT_GE(reader->SizeBytes(), static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

TEST(EpisodeReaderTest, ReadsConcurrentlyWithAWriterThread) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  ASSERT_TRUE(writer->Commit(0).has_value());
  std::atomic<bool> done = false;
  std::jthread recorder([&] {  // joins even if an assertion returns early
    for (Tick through = 100; through <= 3000; through += 100) {
      Record(*writer, through - 99, through);
      if (!writer->Commit(through)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // let the reader interleave
    }
    done = true;
  });
  auto reader = MustOpen(path);
  Tick seen = 0;
  int polls = 0;
  for (;;) {
    const bool was_done = done;
    const Tick latest = reader->LatestTick();
    ASSERT_GE(latest, seen);
    seen = latest;
    // Read after LatestTick, so at least that much is committed; never a torn chunk.
    const auto inputs = reader->Inputs(1, latest);
    ASSERT_EQ(inputs.size(), static_cast<std::size_t>(latest));
    if (latest > 0) {
      ASSERT_EQ(inputs.back(), SampleInput(latest));
    }
    ++polls;
    if (was_done) break;
  }
  recorder.join();
  EXPECT_EQ(seen, 3000);
  EXPECT_GT(polls, 1);
}

TEST(EpisodeReaderTest, OpensWhatAKilledRecorderLeft) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The recorder: commit through tick 300, add more, then wait to be killed.
    auto writer = EpisodeWriter::Create(path, SampleMeta());
    if (!writer) ::_exit(1);
    (*writer)->AddObject(SampleObject(1));
    Record(**writer, 1, 300);
    if (!(*writer)->Commit(300)) ::_exit(2);
    Record(**writer, 301, 370);
    (*writer)->AddObject(SampleObject(2));
    const char byte = 'k';
    if (::write(ready[1], &byte, 1) != 1) ::_exit(3);
    ::pause();
    ::_exit(4);
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));

  std::filesystem::path wal = path;
  wal += "-wal";
  ASSERT_TRUE(std::filesystem::exists(wal)) << "the killed recorder's WAL holds its commits";
  auto reader = MustOpen(path);
  EXPECT_EQ(reader->LatestTick(), 300);
  EXPECT_FALSE(reader->Finished());
  EXPECT_EQ(reader->meta().episode_id, SampleMeta().episode_id);
  EXPECT_EQ(reader->Inputs(1, 400).size(), 300u);
  EXPECT_EQ(reader->KeyframeAtOrBefore(400)->first, 300);
  EXPECT_EQ(reader->Objects().size(), 1u);
  EXPECT_EQ(reader->Track(1, 0, 400).size(), 30u);
  auto second = MustOpen(path);
  EXPECT_EQ(second->LatestTick(), 300);
}

}  // namespace
}  // namespace simrip
