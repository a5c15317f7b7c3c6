// SimRip bench — headless recording of `reference` (simulation, encoding and the store
// together): ticks per second and the multiple of real time.
#include <benchmark/benchmark.h>

#include <atomic>
#include <filesystem>

#include "recorder/scenario_recording.hpp"

namespace simrip {
namespace {

static void BM_RecordReferenceMinute(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "simrip-bench-record.db";
  RecordingPlan plan;
  plan.scenario = "reference";
  plan.ticks = 6000;
  const std::atomic<bool> never{false};
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove(path);
    state.ResumeTiming();
    if (!RecordScenario(plan, path, never)) state.SkipWithError("recording failed");
    state.PauseTiming();
    bytes = std::filesystem::file_size(path);
    state.ResumeTiming();
  }
  std::filesystem::remove(path);
  const double episode_seconds = static_cast<double>(plan.ticks) * plan.model.dt_seconds();
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * plan.ticks), benchmark::Counter::kIsRate);
  state.counters["real_time_x"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * episode_seconds, benchmark::Counter::kIsRate);
  state.counters["MB_per_hour"] = static_cast<double>(bytes) / 1e6 * (3600.0 / episode_seconds);
}
BENCHMARK(BM_RecordReferenceMinute)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
