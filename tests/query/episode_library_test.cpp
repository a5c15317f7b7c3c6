// SimRip — tests for EpisodeLibrary: finding episode files, listing them, opening them lazily.
#include "query/episode_library.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tabletop/scenario_recording.hpp"
#include "database/database.hpp"
#include "database/statement.hpp"
#include "tests/schema/episode_fixtures.hpp"

namespace simrip {
namespace {

using Code = QueryError::Code;
using Paths = std::vector<std::filesystem::path>;

//! Records `ticks` ticks of the scripted `reference` scenario with `seed` into `file`; returns
//! the episode's id. Each file of a test gets its own seed, so ids never collide.
std::string Record(const std::filesystem::path& file, std::uint64_t seed, Tick ticks) {
  RecordingPlan plan;
  plan.seed = seed;
  plan.ticks = ticks;
  const std::atomic<bool> never{false};
  if (const auto recorded = RecordScenario(plan, file, never); !recorded) throw std::runtime_error(recorded.error().message);
  return SummarizeEpisode(file).value().episode_id;
}

//! Sets one text column of `file`'s episode row, as an analyst with sqlite3 could.
void SetEpisodeText(const std::filesystem::path& file, std::string_view column, const std::string& value) {
  Database db(file, SQLITE_OPEN_READWRITE);
  std::string sql = "UPDATE episode SET ";
  sql += column;
  sql += " = ?1";
  Statement(db, sql, Statement::kOnce).Run(value);
}

std::unique_ptr<EpisodeLibrary> MustOpen(const Paths& paths, LibraryOptions options = {}) {
  auto library = EpisodeLibrary::Open(paths, options);
  if (!library) throw std::runtime_error(library.error());
  return std::move(*library);
}

std::string OpenError(const Paths& paths) {
  auto library = EpisodeLibrary::Open(paths);
  return library ? std::string("<opened>") : library.error();
}

std::string IdOf(const QueryService& service) { return service.Status().value().id; }

void ExpectSameInfo(const EpisodeInfo& a, const EpisodeInfo& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.started_at, b.started_at);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.latest_tick, b.latest_tick);
  EXPECT_EQ(a.t_latest, b.t_latest);
  EXPECT_EQ(a.recording, b.recording);
  EXPECT_EQ(a.object_count, b.object_count);
  EXPECT_EQ(a.size_bytes, b.size_bytes);
  EXPECT_EQ(a.scene_file, b.scene_file);
  EXPECT_EQ(a.finished, b.finished);
}

void ExpectSameWorld(const WorldView& a, const WorldView& b) {
  EXPECT_EQ(a.tick, b.tick);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].id, b.objects[i].id);
    EXPECT_EQ(a.objects[i].position, b.objects[i].position);
    EXPECT_EQ(a.objects[i].velocity, b.objects[i].velocity);
    EXPECT_EQ(a.objects[i].status, b.objects[i].status);
  }
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(EpisodeLibraryTest, ListsEveryEpisodeOfAFolderByIdWithoutOpeningAny) {
  testing::TempFolder dir;
  const Tick ticks[] = {300, 100, 200};
  std::vector<std::pair<std::string, std::filesystem::path>> recorded;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto file = dir / ("ep" + std::to_string(seed) + ".db");
    recorded.emplace_back(Record(file, seed, ticks[seed - 1]), file);
  }
  auto library = MustOpen({dir.path()});
  EXPECT_EQ(library->size(), 3u);
  EXPECT_TRUE(library->notes().empty());
  const std::vector<EpisodeInfo> list = library->List().value();
  EXPECT_EQ(library->open_count(), 0u) << "listing opens nothing";
  const std::string default_id = library->DefaultId().value();
  EXPECT_EQ(library->open_count(), 0u) << "naming the default opens nothing";
  EXPECT_EQ(IdOf(*library->Find("").value()), default_id);
  EXPECT_EQ(library->open_count(), 1u);

  std::sort(recorded.begin(), recorded.end());
  ASSERT_EQ(list.size(), 3u);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& [id, file] = recorded[i];
    EXPECT_EQ(list[i].id, id);
    const Tick expected_ticks = ticks[list[i].seed - 1];
    EXPECT_EQ(list[i].latest_tick, expected_ticks);
    EXPECT_DOUBLE_EQ(list[i].t_latest, static_cast<double>(expected_ticks) * 0.01);
    EXPECT_EQ(list[i].size_bytes, static_cast<std::int64_t>(std::filesystem::file_size(file)));
    EXPECT_TRUE(list[i].finished);
    EXPECT_TRUE(list[i].scene_file.empty());
    ExpectSameInfo(list[i], EpisodeQueries::Open(file).value()->Episode().value());
  }
}

TEST(EpisodeLibraryTest, AnswersAsTheEpisodeOpenedDirectly) {
  testing::TempFolder dir;
  const std::string a = Record(dir / "a.db", 1, 150);
  const std::string b = Record(dir / "b.db", 2, 250);
  auto library = MustOpen({dir.path()});
  for (const auto& [id, file] : {std::pair{a, dir / "a.db"}, std::pair{b, dir / "b.db"}}) {
    const auto direct = EpisodeQueries::Open(file).value();
    const auto served = library->Find(id).value();
    EXPECT_EQ(IdOf(*served), id);
    ExpectSameWorld(served->WorldAt(TimeSpec::Latest()).value(), direct->WorldAt(TimeSpec::Latest()).value());
    ExpectSameWorld(served->WorldAt(TimeSpec::At(0.77)).value(), direct->WorldAt(TimeSpec::At(0.77)).value());
    EXPECT_EQ(served->Events(TimeSpec::At(0), TimeSpec::Latest(), std::nullopt, std::nullopt).value().size(),
              direct->Events(TimeSpec::At(0), TimeSpec::Latest(), std::nullopt, std::nullopt).value().size());
    ExpectSameInfo(served->Episode().value(), direct->Episode().value());
  }
  // Opened episodes now answer List themselves, with the same figures as their probes gave.
  const auto list = library->List().value();
  ASSERT_EQ(list.size(), 2u);
  ExpectSameInfo(list[0], library->Find(list[0].id).value()->Episode().value());
}

TEST(EpisodeLibraryTest, TakesFoldersAndFilesTogether) {
  testing::TempFolder folder;
  testing::TempFolder elsewhere;
  const std::string a = Record(folder / "a.db", 1, 50);
  const std::string b = Record(folder / "b.db", 2, 50);
  const std::string c = Record(elsewhere / "c.sqlite", 3, 50);
  auto library = MustOpen({folder.path(), elsewhere / "c.sqlite"});
  EXPECT_EQ(library->size(), 3u);
  for (const std::string& id : {a, b, c}) EXPECT_EQ(IdOf(*library->Find(id).value()), id);
}

TEST(EpisodeLibraryTest, SkipsTruthAndOtherFilesOfAFolderWithANoteEach) {
  testing::TempFolder dir;
  const std::string id = Record(dir / "ep.db", 1, 50);
  std::ofstream(dir / "ep.truth.db") << "ground truth stands here";
  std::ofstream(dir / "notes.txt") << "not a database at all, but long enough to look at...\n";
  Database(dir / "other.sqlite", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE).Exec("CREATE TABLE t (x)");
  std::filesystem::create_directory(dir / "inner");
  Record(dir / "inner" / "deeper.db", 2, 50);  // folders are not searched

  auto library = MustOpen({dir.path()});
  EXPECT_EQ(library->size(), 1u);
  EXPECT_EQ(IdOf(*library->Find("").value()), id);
  const auto& notes = library->notes();
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_TRUE(Contains(notes[0], "ep.truth.db") && Contains(notes[0], "ground truth")) << notes[0];
  EXPECT_TRUE(Contains(notes[1], "notes.txt")) << notes[1];
  EXPECT_TRUE(Contains(notes[2], "other.sqlite")) << notes[2];
  for (const std::string& note : notes) EXPECT_TRUE(note.starts_with("skipped ")) << note;
}

TEST(EpisodeLibraryTest, MissingPathsNonEpisodeFilesAndEmptyFoldersAreErrors) {
  testing::TempFolder dir;
  Record(dir / "ep.db", 1, 50);
  std::ofstream(dir / "notes.txt") << "not a database at all, but long enough to look at...\n";
  testing::TempFolder empty;
  testing::TempFolder strays;
  std::ofstream(strays / "readme.txt") << "nothing recorded here, only words and more words.......\n";

  const std::string missing = OpenError({dir.path(), dir / "nope.db"});
  EXPECT_TRUE(Contains(missing, (dir / "nope.db").string()) && Contains(missing, "no such")) << missing;
  const std::string named = OpenError({dir / "ep.db", dir / "notes.txt"});
  EXPECT_TRUE(Contains(named, (dir / "notes.txt").string()) && Contains(named, "not an episode")) << named;
  const std::string none = OpenError({empty.path()});
  EXPECT_TRUE(Contains(none, "no SimRip episodes") && Contains(none, empty.path().string())) << none;
  const std::string only_strays = OpenError({strays.path()});
  EXPECT_TRUE(Contains(only_strays, "no SimRip episodes") && Contains(only_strays, "readme.txt")) << only_strays;
  EXPECT_EQ(OpenError({}).find("no SimRip episodes"), 0u);
}

TEST(EpisodeLibraryTest, ASecondFileWithTheSameIdIsSkippedNamingBoth) {
  testing::TempFolder dir;
  const std::string id = Record(dir / "a.db", 1, 50);
  std::filesystem::copy_file(dir / "a.db", dir / "b.db");
  auto library = MustOpen({dir.path()});
  EXPECT_EQ(library->size(), 1u);
  ASSERT_EQ(library->notes().size(), 1u);
  const std::string& note = library->notes()[0];
  EXPECT_TRUE(Contains(note, (dir / "b.db").string()) && Contains(note, (dir / "a.db").string()) && Contains(note, id))
      << note;
}

TEST(EpisodeLibraryTest, TheDefaultIsTheOnlyEpisodeOrTheOneStartedLatest) {
  testing::TempFolder one;
  const std::string only = Record(one / "only.db", 1, 50);
  EXPECT_EQ(IdOf(*MustOpen({one.path()})->Find("").value()), only);

  testing::TempFolder dir;
  std::vector<std::string> ids;
  const char* starts[] = {"2026-01-02T00:00:00Z", "2026-01-03T00:00:00Z", "2026-01-01T00:00:00Z"};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto file = dir / ("ep" + std::to_string(seed) + ".db");
    ids.push_back(Record(file, seed, 50));
    SetEpisodeText(file, "started_at", starts[seed - 1]);
  }
  EXPECT_EQ(IdOf(*MustOpen({dir.path()})->Find("").value()), ids[1]);

  // Started in the same second: the larger id wins.
  SetEpisodeText(dir / "ep3.db", "started_at", starts[1]);
  EXPECT_EQ(IdOf(*MustOpen({dir.path()})->Find("").value()), std::max(ids[1], ids[2]));
}

TEST(EpisodeLibraryTest, AnUnknownIdNamesAFewIdsToUse) {
  testing::TempFolder dir;
  const std::string id = Record(dir / "ep0.db", 1, 50);
  std::vector<std::string> ids = {id};
  for (int copy = 1; copy <= 6; ++copy) {
    const auto file = dir / ("ep" + std::to_string(copy) + ".db");
    std::filesystem::copy_file(dir / "ep0.db", file);
    ids.push_back(id + "-copy" + std::to_string(copy));
    SetEpisodeText(file, "episode_id", ids.back());
  }
  std::sort(ids.begin(), ids.end());
  auto library = MustOpen({dir.path()});
  const auto unknown = library->Find("nonesuch");
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().code, Code::kUnknownEpisode);
  const std::string& message = unknown.error().message;
  for (std::size_t i = 0; i < 5; ++i) EXPECT_TRUE(Contains(message, "'" + ids[i] + "'")) << message;
  EXPECT_FALSE(Contains(message, "'" + ids[5] + "'")) << message;
  EXPECT_TRUE(Contains(message, "nonesuch") && Contains(message, "2 more") && Contains(message, "/v1/episodes"))
      << message;
}

TEST(EpisodeLibraryTest, OpensLazilyAndClosesTheLeastRecentlyUsedPastMaxOpen) {
  testing::TempFolder dir;
  const std::string a = Record(dir / "a.db", 1, 120);
  const std::string b = Record(dir / "b.db", 2, 120);
  const std::string c = Record(dir / "c.db", 3, 120);
  auto library = MustOpen({dir.path()}, {.max_open = 2});
  EXPECT_EQ(library->open_count(), 0u);

  const auto first_a = library->Find(a).value();
  EXPECT_EQ(library->open_count(), 1u);
  const auto first_b = library->Find(b).value();
  EXPECT_EQ(library->Find(a).value(), first_a) << "open episodes are served again, not reopened";
  const auto first_c = library->Find(c).value();  // b was used least recently: it closes
  EXPECT_EQ(library->open_count(), 2u);
  EXPECT_EQ(library->Find(a).value(), first_a);
  EXPECT_EQ(library->Find(c).value(), first_c);
  EXPECT_NE(library->Find(b).value(), first_b) << "b was closed and is opened again";
  EXPECT_EQ(library->open_count(), 2u);

  // Opening b again closed a; and the b held since its first Find, as a request in flight
  // would hold it, still answers.
  EXPECT_NE(library->Find(a).value(), first_a);
  const auto world = first_b->WorldAt(TimeSpec::Latest());
  ASSERT_TRUE(world.has_value()) << world.error().message;
  EXPECT_EQ(world->tick, 120);
  EXPECT_EQ(IdOf(*first_b), b);
}

TEST(EpisodeLibraryTest, AnUnfinishedEpisodeIsProbedAgainOnEveryList) {
  testing::TempFolder dir;
  Record(dir / "done.db", 1, 50);
  RecordingPlan plan;
  plan.seed = 2;
  auto writer = EpisodeWriter::Create(dir / "live.db", MetaFor(plan)).value();
  ASSERT_TRUE(writer->Commit(10).has_value());

  auto library = MustOpen({dir.path()});
  EXPECT_TRUE(library->notes().empty()) << "the WAL beside a live episode is part of it: " << library->notes()[0];
  const auto live_of = [&] {
    const std::vector<EpisodeInfo> list = library->List().value();
    for (const EpisodeInfo& info : list) {
      if (info.seed == 2) return info;
    }
    throw std::runtime_error("the live episode is not listed");
  };
  EXPECT_EQ(live_of().latest_tick, 10);
  EXPECT_FALSE(live_of().finished);
  ASSERT_TRUE(writer->Commit(20).has_value());
  EXPECT_EQ(live_of().latest_tick, 20);
  ASSERT_TRUE(writer->Finish(30).has_value());
  EXPECT_EQ(live_of().latest_tick, 30);
  EXPECT_TRUE(live_of().finished);
}

TEST(EpisodeLibraryTest, AFileThatFailsToOpenIsAnInternalErrorNamingIt) {
  testing::TempFolder dir;
  const std::string id = Record(dir / "ep.db", 1, 50);
  auto library = MustOpen({dir.path()});
  std::ofstream(dir / "ep.db", std::ios::trunc) << "overwritten by something else entirely, long enough\n";
  const auto found = library->Find(id);
  ASSERT_FALSE(found.has_value());
  EXPECT_EQ(found.error().code, Code::kInternal);
  EXPECT_TRUE(Contains(found.error().message, (dir / "ep.db").string())) << found.error().message;
  EXPECT_EQ(library->open_count(), 0u);
}

TEST(EpisodeLibraryTest, FindsFromManyThreadsAtOnce) {
  testing::TempFolder dir;
  std::vector<std::string> ids;
  std::vector<Tick> latest;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    latest.push_back(100 * static_cast<Tick>(seed));
    ids.push_back(Record(dir / ("ep" + std::to_string(seed) + ".db"), seed, latest.back()));
  }
  auto library = MustOpen({dir.path()}, {.max_open = 2});  // three episodes, two open: they churn

  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int thread = 0; thread < 4; ++thread) {
    threads.emplace_back([&, thread] {
      for (int i = 0; i < 40; ++i) {
        const std::size_t which = static_cast<std::size_t>(thread + i) % ids.size();
        const auto service = library->Find(ids[which]);
        if (!service) {
          ++wrong;
          continue;
        }
        const auto world = (*service)->WorldAt(TimeSpec::Latest());
        if (!world || world->tick != latest[which] || IdOf(**service) != ids[which]) ++wrong;
        if (i % 10 == 0 && library->List().value().size() != ids.size()) ++wrong;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_LE(library->open_count(), 2u);
}

}  // namespace
}  // namespace simrip
