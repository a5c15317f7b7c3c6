// SimRip bench — headless recording (simulation, encoding and the store together) of the
// scripted `reference` and of tabletop scenarios: ticks per second and the multiple of real time.
#include <benchmark/benchmark.h>

#include <atomic>
#include <filesystem>

#include "plant/truth_log.hpp"
#include "tabletop/scenario_recording.hpp"

namespace simrip {
namespace {

//! Records `scenario` for a minute of episode per iteration (state.range unused). Timed by
//! the wall clock: OpenCV's colour conversion runs on its own worker threads, which the main
//! thread's CPU time would leave out.
void RecordMinute(benchmark::State& state, const std::string& scenario) {
  const auto path = std::filesystem::temp_directory_path() / "simrip-bench-record.db";
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.ticks = 6000;
  const std::atomic<bool> never{false};
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove(path);
    std::filesystem::remove(TruthPathFor(path));
    state.ResumeTiming();
    if (!RecordScenario(plan, path, never)) state.SkipWithError("recording failed");
    state.PauseTiming();
    bytes = std::filesystem::file_size(path);
    state.ResumeTiming();
  }
  std::filesystem::remove(path);
  std::filesystem::remove(TruthPathFor(path));
  const double episode_seconds = static_cast<double>(plan.ticks) * plan.model.dt_seconds();
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * plan.ticks), benchmark::Counter::kIsRate);
  state.counters["real_time_x"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * episode_seconds, benchmark::Counter::kIsRate);
  state.counters["MB_per_hour"] = static_cast<double>(bytes) / 1e6 * (3600.0 / episode_seconds);
}
static void BM_RecordReferenceMinute(benchmark::State& state) { RecordMinute(state, "reference"); }
BENCHMARK(BM_RecordReferenceMinute)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// Tabletop scenarios, the whole loop: the plant and Ripley's controller at 5 ms, the head
// camera rendered and perceived at 10 Hz, the world at 10 ms, the store, the truth log at
// 10 Hz; a minute each, past the script's end (the plant keeps running).
static void BM_RecordDragMinute(benchmark::State& state) { RecordMinute(state, "drag"); }
BENCHMARK(BM_RecordDragMinute)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
static void BM_RecordWeighMinute(benchmark::State& state) { RecordMinute(state, "weigh"); }
BENCHMARK(BM_RecordWeighMinute)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
static void BM_RecordCrowdMinute(benchmark::State& state) { RecordMinute(state, "crowd"); }
BENCHMARK(BM_RecordCrowdMinute)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
