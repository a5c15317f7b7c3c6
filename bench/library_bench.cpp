// SimRip bench — a library of 1,000 small episodes: opening it (probing every file; time and
// resident memory), listing it, and the first query of an episode not yet opened.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "query/episode_library.hpp"
#include "tabletop/scenario_recording.hpp"
#include "database/database.hpp"
#include "database/statement.hpp"

namespace simrip {
namespace {

constexpr int kEpisodes = 1000;
constexpr Tick kEpisodeTicks = 200;  // two seconds of `reference`

//! 1,000 finished episodes in a fresh temporary folder, removed at exit. Recording each would
//! take minutes, so one is recorded and copied 999 times; an sqlite3 UPDATE gives each copy
//! its own episode_id (the library skips a second file with an id it has seen).
class LibraryFolder {
 public:
  LibraryFolder()
      : path_(std::filesystem::temp_directory_path() / ("simrip-bench-library-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    RecordingPlan plan;
    plan.ticks = kEpisodeTicks;
    const std::atomic<bool> never{false};
    const auto first = FileOf(0);
    if (!RecordScenario(plan, first, never)) throw std::runtime_error("could not record the bench episode");
    const std::string id = SummarizeEpisode(first).value().episode_id;
    for (int i = 1; i < kEpisodes; ++i) {
      std::filesystem::copy_file(first, FileOf(i));
      Database db(FileOf(i), SQLITE_OPEN_READWRITE);
      std::string copy_id = id;
      copy_id += "-copy";
      copy_id += std::to_string(i);
      Statement(db, "UPDATE episode SET episode_id = ?1", Statement::kOnce).Run(copy_id);
    }
  }
  ~LibraryFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path FileOf(int i) const {
    std::string name = "episode-";
    name += std::to_string(10000 + i).substr(1);  // zero-padded: name order is creation order
    name += ".db";
    return path_ / name;
  }
  std::filesystem::path path_;
};

const LibraryFolder& Folder() {
  static const LibraryFolder folder;
  return folder;
}

std::unique_ptr<EpisodeLibrary> OpenLibrary() {
  const std::filesystem::path paths[] = {Folder().path()};
  auto library = EpisodeLibrary::Open(paths);
  if (!library) throw std::runtime_error(library.error());
  if ((*library)->size() != kEpisodes) throw std::runtime_error("the bench library lacks episodes");
  return std::move(*library);
}

//! A field of /proc/self/status ("VmRSS", "VmHWM"), in MB.
double StatusMB(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with(field + ":")) return std::stod(line.substr(field.size() + 1)) / 1024.0;
  }
  return 0.0;
}

//! Resets VmHWM to the current RSS (Linux: "5" to clear_refs), so it then shows the peak of
//! what follows.
void ResetPeakRss() { std::ofstream("/proc/self/clear_refs") << "5"; }

static void BM_OpenLibraryOf1000(benchmark::State& state) {
  Folder();
  double growth = 0.0;
  double peak_growth = 0.0;
  double peak = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const double before = StatusMB("VmRSS");
    ResetPeakRss();
    state.ResumeTiming();
    auto library = OpenLibrary();
    state.PauseTiming();
    growth = std::max(growth, StatusMB("VmRSS") - before);
    peak = std::max(peak, StatusMB("VmHWM"));
    peak_growth = std::max(peak_growth, StatusMB("VmHWM") - before);
    library.reset();
    state.ResumeTiming();
  }
  state.counters["rss_growth_MB"] = growth;
  state.counters["peak_growth_MB"] = peak_growth;
  state.counters["VmHWM_MB"] = peak;
}
BENCHMARK(BM_OpenLibraryOf1000)->Unit(benchmark::kMillisecond)->Iterations(10);

//! For comparison: what probing would cost if every file were opened as an EpisodeReader.
static void BM_ReaderOpenOfEach1000(benchmark::State& state) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(Folder().path())) files.push_back(entry.path());
  for (auto _ : state) {
    for (const auto& file : files) benchmark::DoNotOptimize(EpisodeReader::Open(file).value()->LatestTick());
  }
}
BENCHMARK(BM_ReaderOpenOfEach1000)->Unit(benchmark::kMillisecond)->Iterations(5);

static void BM_ListLibraryOf1000(benchmark::State& state) {
  const auto library = OpenLibrary();
  for (auto _ : state) benchmark::DoNotOptimize(library->List().value().size());
}
BENCHMARK(BM_ListLibraryOf1000)->Unit(benchmark::kMicrosecond)->Iterations(200);

//! Every iteration asks a different episode, none opened before: the lazy open, the first
//! world replay, and (past the 16 kept open) closing the least recently used.
static void BM_FirstFindAndWorldAtLatest(benchmark::State& state) {
  const auto library = OpenLibrary();
  const auto list = library->List().value();
  std::size_t next = 0;
  for (auto _ : state) {
    const auto service = library->Find(list[next++].id).value();
    benchmark::DoNotOptimize(service->WorldAt(TimeSpec::Latest()).value().tick);
  }
  state.counters["open_after"] = static_cast<double>(library->open_count());
}
BENCHMARK(BM_FirstFindAndWorldAtLatest)->Unit(benchmark::kMicrosecond)->Iterations(kEpisodes);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
