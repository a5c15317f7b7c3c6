// SimRip — tests for EpisodeWriter: creation, round trips, commits, failure and finishing.
#include <gtest/gtest.h>

#include "episode_fixtures.hpp"
#include "schema/episode_store.hpp"
#include "schema/input_chunk.hpp"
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


std::string Query(const std::filesystem::path& path, const std::string& sql) {
  Database db(path, SQLITE_OPEN_READONLY);
  Statement statement(db, sql);
  auto row = statement.Query();
  return row.Next() ? row.Text(0) : std::string("<no row>");
}

bool Exists(const std::filesystem::path& path, const char* suffix) {
  std::filesystem::path file = path;
  file += suffix;
  return std::filesystem::exists(file);
}

TEST(EpisodeWriterTest, RefusesAnExistingPathAndLeavesItAlone) {
  testing::TempFolder dir;
  const auto path = dir / "taken.sqlite";
  std::ofstream(path) << "precious";
  const auto writer = EpisodeWriter::Create(path, SampleMeta());
  ASSERT_FALSE(writer.has_value());
  EXPECT_EQ(writer.error().code, Code::kExists);
  EXPECT_NE(writer.error().message.find("taken.sqlite"), std::string::npos);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");

  MustCreate(dir / "episode.sqlite");
  const auto again = EpisodeWriter::Create(dir / "episode.sqlite", SampleMeta());
  ASSERT_FALSE(again.has_value());
  EXPECT_EQ(again.error().code, Code::kExists);
}

TEST(EpisodeWriterTest, MissingDirectoryIsAnIoErrorAndLeavesNoFile) {
  testing::TempFolder dir;
  const auto path = dir / "no-such-dir" / "episode.sqlite";
  const auto writer = EpisodeWriter::Create(path, SampleMeta());
  ASSERT_FALSE(writer.has_value());
  EXPECT_EQ(writer.error().code, Code::kIo);
  EXPECT_NE(writer.error().message.find("no-such-dir"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(EpisodeWriterTest, MisuseThrows) {
  testing::TempFolder dir;
  EpisodeMeta bad = SampleMeta();
  bad.dt_ns = 0;
  EXPECT_THROW((void)EpisodeWriter::Create(dir / "bad.sqlite", bad), std::invalid_argument);
  bad = SampleMeta();
  bad.track_period = 0;
  EXPECT_THROW((void)EpisodeWriter::Create(dir / "bad.sqlite", bad), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.sqlite"));

  auto writer = MustCreate(dir / "episode.sqlite");
  writer->AddInput(5, SampleInput(5));
  EXPECT_THROW(writer->AddInput(7, SampleInput(7)), std::logic_error);
  EXPECT_THROW(writer->AddInput(5, SampleInput(5)), std::logic_error);
  writer->AddInput(6, SampleInput(6));
  ASSERT_TRUE(writer->Commit(6).has_value());
  EXPECT_THROW((void)writer->Commit(5), std::logic_error);
  ASSERT_TRUE(writer->Finish(6).has_value());
  EXPECT_THROW(writer->AddKeyframe(7, SampleState(7)), std::logic_error);
  EXPECT_THROW((void)writer->Commit(7), std::logic_error);
}

TEST(EpisodeWriterTest, EveryRowKindRoundTrips) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  for (ObjectId id = 1; id <= 3; ++id) writer->AddObject(SampleObject(id));
  ObjectRow changed = SampleObject(2);
  changed.properties.color = {"red", {255, 0, 0}};
  changed.first_tick = 999;  // later than the first sighting: the earliest stays
  writer->AddObject(changed);
  writer->AddKeyframe(0, SampleState(0));
  writer->AddKeyframe(50, Bytes{1, 2, 3});
  writer->AddKeyframe(50, SampleState(50));  // replaces
  writer->AddKeyframe(100, Bytes{});
  writer->AddTrack(SampleTrack(1, 10));
  writer->AddTrack(SampleTrack(1, 20));
  TrackRow moved = SampleTrack(1, 20);
  moved.position_um = {-1, -2, -3};
  writer->AddTrack(moved);  // replaces
  writer->AddTrack(SampleTrack(2, 10));
  const std::vector<Event> events = {{10, EventType::kAppeared, 1, 0},
                                     {10, EventType::kCollided, 2, 1},
                                     {10, EventType::kUserMoved, 0, 0},
                                     {60, EventType::kLeftView, 3, 0}};
  for (const Event& event : events) writer->AddEvent(event);
  for (Tick tick = 1; tick <= 100; ++tick) writer->AddInput(tick, SampleInput(tick));
  ASSERT_TRUE(writer->Commit(100).has_value());

  auto reader = MustOpen(path);
  const EpisodeMeta expected = SampleMeta();
  const EpisodeMeta& meta = reader->meta();
  EXPECT_EQ(meta.episode_id, expected.episode_id);
  EXPECT_EQ(meta.scenario, expected.scenario);
  EXPECT_EQ(meta.seed, expected.seed);
  EXPECT_EQ(meta.software_version, expected.software_version);
  EXPECT_EQ(meta.started_at, expected.started_at);
  EXPECT_EQ(meta.dt_ns, expected.dt_ns);
  EXPECT_EQ(meta.keyframe_period, expected.keyframe_period);
  EXPECT_EQ(meta.track_period, expected.track_period);
  EXPECT_EQ(meta.model, expected.model);
  EXPECT_EQ(reader->LatestTick(), 100);
  EXPECT_FALSE(reader->Finished());

  const auto objects = reader->Objects();
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].properties, SampleObject(1).properties);
  EXPECT_EQ(objects[0].first_tick, SampleObject(1).first_tick);
  EXPECT_EQ(objects[1].properties, changed.properties);
  EXPECT_EQ(objects[1].first_tick, SampleObject(2).first_tick);
  EXPECT_EQ(reader->Object(3)->properties, SampleObject(3).properties);
  EXPECT_FALSE(reader->Object(4).has_value());

  EXPECT_EQ(reader->KeyframeAtOrBefore(0)->second, SampleState(0));
  EXPECT_EQ(reader->KeyframeAtOrBefore(50)->second, SampleState(50));
  const auto empty = reader->KeyframeAtOrBefore(1000);
  ASSERT_TRUE(empty.has_value());
  EXPECT_EQ(empty->first, 100);
  EXPECT_TRUE(empty->second.empty());

  const auto track = reader->Track(1, 0, 100);
  ASSERT_EQ(track.size(), 2u);
  EXPECT_EQ(track[0], SampleTrack(1, 10));
  EXPECT_EQ(track[1], moved);
  EXPECT_EQ(reader->Track(2, 0, 100), std::vector<TrackRow>{SampleTrack(2, 10)});

  EXPECT_EQ(reader->Events(0, 100), events);

  const auto inputs = reader->Inputs(1, 100);
  ASSERT_EQ(inputs.size(), 100u);
  for (Tick tick = 1; tick <= 100; ++tick) EXPECT_EQ(inputs[tick - 1], SampleInput(tick));
}

TEST(EpisodeWriterTest, SceneAndSceneFileRoundTrip) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  EpisodeMeta meta = SampleMeta();
  meta.scene = R"({"objects":[{"shape":"ball","radius":0.03,"color":"blue","position":[0.1,0.2]}]})";
  meta.scene_file = "my_table.json";
  auto writer = EpisodeWriter::Create(path, meta);
  ASSERT_TRUE(writer.has_value()) << writer.error().message;
  ASSERT_TRUE((*writer)->Finish(0).has_value());
  EXPECT_EQ(MustOpen(path)->meta().scene, meta.scene);
  EXPECT_EQ(MustOpen(path)->meta().scene_file, meta.scene_file);
  EXPECT_EQ(Query(path, "SELECT scene_file FROM episode"), "my_table.json");
}

TEST(EpisodeWriterTest, CommandLogRowsAreReplacedByTheirEndAndCommittedWithTheirTick) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  CommandRow touch{1, 12, "touch", R"({"action":"touch"})", std::nullopt, ""};
  const CommandRow running = touch;
  writer->AddCommand(touch);
  ASSERT_TRUE(writer->Commit(20).has_value());
  EXPECT_EQ(MustOpen(path)->Commands(), std::vector<CommandRow>{touch}) << "a running command: no end yet";

  touch.end_tick = 150;
  touch.outcome = R"({"succeeded":true,"reason":""})";
  const CommandRow refused{2, 150, "grasp", R"({"action":"grasp"})", 150, R"({"succeeded":false,"reason":"held"})"};
  writer->AddCommand(touch);
  writer->AddCommand(refused);
  EXPECT_EQ(MustOpen(path)->Commands(), std::vector<CommandRow>{running}) << "uncommitted rows are not seen";
  ASSERT_TRUE(writer->Finish(150).has_value());
  EXPECT_EQ(MustOpen(path)->Commands(), (std::vector<CommandRow>{touch, refused}));
  // The analysts' view: seconds from the episode's dt (10 ms in the sample) and the outcome's fields.
  EXPECT_EQ(Query(path, "SELECT t || ' ' || end_t || ' ' || succeeded FROM commands_t WHERE seq = 1"), "0.12 1.5 1");
  EXPECT_EQ(Query(path, "SELECT reason FROM commands_t WHERE seq = 2"), "held");
}

TEST(EpisodeWriterTest, NoSceneIsStoredAsNull) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  ASSERT_TRUE(MustCreate(path)->Commit(0).has_value());
  EXPECT_EQ(Query(path, "SELECT scene IS NULL AND scene_file IS NULL FROM episode"), "1");
  auto reader = MustOpen(path);
  EXPECT_TRUE(reader->meta().scene.empty());
  EXPECT_TRUE(reader->meta().scene_file.empty());
}

TEST(EpisodeWriterTest, InputsSpanChunksAndCommits) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  auto reader = MustOpen(path);
  Tick added = 0;
  // Commits inside a chunk, on its last tick, on the first of the next, and twice in a row.
  for (Tick through : {37, 100, 101, 101, 199, 250, 431}) {
    for (; added < through; ++added) writer->AddInput(added + 1, SampleInput(added + 1));
    ASSERT_TRUE(writer->Commit(through).has_value());
    const auto inputs = reader->Inputs(1, 1000);
    ASSERT_EQ(inputs.size(), static_cast<std::size_t>(through));
    for (Tick tick = 1; tick <= through; ++tick) {
      ASSERT_EQ(inputs[tick - 1], SampleInput(tick)) << "tick " << tick << " after " << through;
    }
  }
  const auto middle = reader->Inputs(95, 205);
  ASSERT_EQ(middle.size(), 111u);
  EXPECT_EQ(middle.front(), SampleInput(95));
  EXPECT_EQ(middle.back(), SampleInput(205));
  EXPECT_EQ(reader->Inputs(150, 150), std::vector<Bytes>{SampleInput(150)});
  EXPECT_EQ(reader->Inputs(0, 10).size(), 0u);  // nothing drives a step into tick 0
  EXPECT_EQ(reader->Inputs(10, 9).size(), 0u);
  EXPECT_EQ(reader->Inputs(432, 500).size(), 0u);

  // Chunks hold kInputChunkTicks ticks each; the last, partial one was rewritten in place.
  Database db(path, SQLITE_OPEN_READONLY);
  Statement chunks(db, "SELECT first_tick, tick_count FROM input_chunks ORDER BY first_tick");
  auto row = chunks.Query();
  for (Tick first = 1; first <= 431; first += kInputChunkTicks) {
    ASSERT_TRUE(row.Next());
    EXPECT_EQ(row.Int(0), first);
    EXPECT_EQ(row.Int(1), std::min<Tick>(kInputChunkTicks, 431 - first + 1));
  }
  EXPECT_FALSE(row.Next());
}

TEST(EpisodeWriterTest, UncommittedRowsAreInvisibleAndLostWithTheWriter) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  writer->AddObject(SampleObject(1));
  writer->AddKeyframe(0, SampleState(0));
  for (Tick tick = 1; tick <= 60; ++tick) writer->AddInput(tick, SampleInput(tick));
  writer->AddTrack(SampleTrack(1, 50));
  ASSERT_TRUE(writer->Commit(60).has_value());

  writer->AddObject(SampleObject(2));
  writer->AddKeyframe(100, SampleState(100));
  for (Tick tick = 61; tick <= 130; ++tick) writer->AddInput(tick, SampleInput(tick));
  writer->AddTrack(SampleTrack(1, 120));
  writer->AddEvent({110, EventType::kCollided, 1, 2});

  auto check = [&](EpisodeReader& reader) {
    EXPECT_EQ(reader.LatestTick(), 60);
    EXPECT_EQ(reader.Objects().size(), 1u);
    EXPECT_EQ(reader.KeyframeAtOrBefore(1000)->first, 0);
    EXPECT_EQ(reader.Inputs(1, 200).size(), 60u);
    EXPECT_EQ(reader.TrackAtOrBefore(1, 1000)->tick, 50);
    EXPECT_TRUE(reader.Events(0, 1000).empty());
  };
  {
    auto reader = MustOpen(path);
    check(*reader);
  }
  writer.reset();
  EXPECT_FALSE(Exists(path, "-wal")) << "the last connection folds the WAL in on close";
  auto reader = MustOpen(path);
  check(*reader);
  EXPECT_FALSE(reader->Finished());
}

TEST(EpisodeWriterTest, FinishLeavesOnePlainSoundFile) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  EXPECT_EQ(Query(path, "PRAGMA journal_mode"), "wal");
  for (Tick tick = 1; tick <= 500; ++tick) {
    writer->AddInput(tick, SampleInput(tick));
    if (tick % 50 == 0) writer->AddKeyframe(tick, SampleState(tick));
    if (tick % 10 == 0) {
      for (ObjectId id = 1; id <= 5; ++id) writer->AddTrack(SampleTrack(id, tick));
    }
    if (tick % 100 == 0) {
      ASSERT_TRUE(writer->Commit(tick).has_value());
    }
  }
  for (Tick tick = 501; tick <= 520; ++tick) writer->AddInput(tick, SampleInput(tick));
  ASSERT_TRUE(writer->Finish(520).has_value());
  EXPECT_FALSE(Exists(path, "-wal"));
  EXPECT_EQ(Query(path, "PRAGMA journal_mode"), "delete");
  EXPECT_EQ(Query(path, "PRAGMA integrity_check"), "ok");
  writer.reset();

  auto reader = MustOpen(path);
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), 520);
  EXPECT_EQ(reader->Inputs(1, 520).size(), 520u);
  EXPECT_EQ(reader->Track(3, 0, 520).size(), 50u);
  EXPECT_EQ(reader->SizeBytes(), static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

TEST(EpisodeWriterTest, FinishWithAReaderAttachedStaysWalAndComplete) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  auto reader = MustOpen(path);
  for (Tick tick = 1; tick <= 150; ++tick) writer->AddInput(tick, SampleInput(tick));
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(writer->Finish(150).has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1))
      << "Finish must not wait for readers to leave";
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->Inputs(1, 150).size(), 150u);
  EXPECT_EQ(Query(path, "PRAGMA journal_mode"), "wal");
  writer.reset();
  reader.reset();
  EXPECT_EQ(Query(path, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(MustOpen(path)->LatestTick(), 150);
}

TEST(EpisodeWriterTest, FullDiskFailsTheCommitAndKeepsEarlierOnes) {
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  // PRAGMA max_page_count makes SQLite report SQLITE_FULL exactly as a full disk would.
  auto writer = MustCreate(path, WriterOptions{.max_file_bytes = 256 * 1024});
  Tick tick = 0;
  for (; tick < 100; ++tick) {
    writer->AddInput(tick + 1, SampleInput(tick + 1));
    if ((tick + 1) % 50 == 0) writer->AddKeyframe(tick + 1, SampleState(tick + 1));
  }
  ASSERT_TRUE(writer->Commit(100).has_value());

  std::expected<void, StoreError> committed;
  for (; tick < 100'000 && committed; ++tick) {
    writer->AddInput(tick + 1, SampleInput(tick + 1));
    writer->AddKeyframe(tick + 1, SampleState(tick + 1));
    if ((tick + 1) % 100 == 0) committed = writer->Commit(tick + 1);
  }
  ASSERT_FALSE(committed.has_value()) << "256 KB cannot hold " << tick << " keyframes";
  EXPECT_EQ(committed.error().code, Code::kDiskFull);
  EXPECT_NE(committed.error().message.find("episode.sqlite"), std::string::npos);
  const Tick last_good = (tick / 100 - 1) * 100;
  ASSERT_GE(last_good, 100);

  // Sticky: the writer does not pretend later commits work.
  writer->AddInput(tick + 1, SampleInput(tick + 1));
  const auto later = writer->Commit(tick + 1);
  ASSERT_FALSE(later.has_value());
  EXPECT_EQ(later.error().code, Code::kDiskFull);
  writer.reset();

  EXPECT_EQ(Query(path, "PRAGMA integrity_check"), "ok");
  auto reader = MustOpen(path);
  EXPECT_EQ(reader->LatestTick(), last_good);
  const auto inputs = reader->Inputs(1, tick + 10);
  ASSERT_EQ(inputs.size(), static_cast<std::size_t>(last_good));
  EXPECT_EQ(inputs.back(), SampleInput(last_good));
  EXPECT_EQ(reader->KeyframeAtOrBefore(tick + 10)->first, last_good);
  EXPECT_EQ(reader->KeyframeAtOrBefore(50)->second, SampleState(50));
}

TEST(EpisodeWriterTest, AnHourFitsTheSpaceBudget) {
  // Six minutes at the rates the design budgets (100 ticks/s, 60-byte inputs, a 5 KB keyframe
  // every 50 ticks, 20 track rows every 10 ticks) must stay under a tenth of 100 MB.
  testing::TempFolder dir;
  const auto path = dir / "episode.sqlite";
  auto writer = MustCreate(path);
  constexpr Tick kTicks = 36'000;
  for (Tick tick = 1; tick <= kTicks; ++tick) {
    writer->AddInput(tick, Bytes(60, static_cast<std::uint8_t>(tick)));
    if (tick % 50 == 0) writer->AddKeyframe(tick, SampleState(tick));
    if (tick % 10 == 0) {
      for (ObjectId id = 1; id <= 20; ++id) writer->AddTrack(SampleTrack(id, tick));
    }
    if (tick % 100 == 0) {
      ASSERT_TRUE(writer->Commit(tick).has_value());
    }
  }
  ASSERT_TRUE(writer->Finish(kTicks).has_value());
  writer.reset();
  const auto bytes = std::filesystem::file_size(path);
  EXPECT_LT(bytes, 10'000'000u) << bytes << " bytes for six minutes";
  std::cout << "six minutes: " << bytes << " bytes, " << bytes * 10 / 1'000'000 << " MB/hour\n";
}

}  // namespace
}  // namespace simrip
