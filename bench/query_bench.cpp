// SimRip bench — "where was X at t" in-process, on the track grid, on keyframes and at
// arbitrary ticks of a one-hour `reference` episode; p50/p99 per call as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "bench/bench_episode.hpp"
#include "query/episode_queries.hpp"

namespace simrip {
namespace {

EpisodeQueries& Queries() {
  static auto queries = EpisodeQueries::Open(bench::ReferenceEpisode()).value();
  return *queries;
}

//! Times each call of `ask` at ticks drawn by `pick`, reporting the median and the 99th percentile.
template <typename Pick, typename Ask>
void MeasureLatency(benchmark::State& state, Pick pick, Ask ask) {
  std::mt19937_64 random(42);
  std::vector<double> micros;
  for (auto _ : state) {
    const Tick tick = pick(random);
    const auto start = std::chrono::steady_clock::now();
    ask(tick, random);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(micros.begin(), micros.end());
  state.counters["p50_us"] = micros[micros.size() / 2];
  state.counters["p99_us"] = micros[micros.size() * 99 / 100];
}

Tick Latest() { return Queries().Episode().value().latest_tick; }

void AskObject(Tick tick, std::mt19937_64& random) {
  const auto id = static_cast<ObjectId>(1 + random() % 20);
  auto answer = Queries().ObjectAt(id, TimeSpec::At(static_cast<double>(tick) * 0.01));
  if (!answer) throw std::runtime_error(answer.error().message);
  benchmark::DoNotOptimize(answer->object.position);
}

static void BM_ObjectAtTrackGridTick(benchmark::State& state) {
  const Tick grids = Latest() / 10;
  MeasureLatency(state, [&](auto& r) { return static_cast<Tick>(1 + r() % grids) * 10; }, AskObject);
}
BENCHMARK(BM_ObjectAtTrackGridTick)->Iterations(20000);

static void BM_ObjectAtKeyframeTick(benchmark::State& state) {
  const Tick keyframes = Latest() / 50;
  MeasureLatency(state, [&](auto& r) { return static_cast<Tick>(1 + r() % keyframes) * 50 + 0; }, AskObject);
}
BENCHMARK(BM_ObjectAtKeyframeTick)->Iterations(20000);

static void BM_ObjectAtArbitraryTick(benchmark::State& state) {
  const Tick latest = Latest();
  MeasureLatency(state, [&](auto& r) { return static_cast<Tick>(r() % latest); }, AskObject);
}
BENCHMARK(BM_ObjectAtArbitraryTick)->Iterations(3000);

static void BM_WorldAtArbitraryTick(benchmark::State& state) {
  const Tick latest = Latest();
  MeasureLatency(state, [&](auto& r) { return static_cast<Tick>(r() % latest); }, [](Tick tick, auto&) {
    auto answer = Queries().WorldAt(TimeSpec::At(static_cast<double>(tick) * 0.01));
    if (!answer) throw std::runtime_error(answer.error().message);
    benchmark::DoNotOptimize(answer->objects.data());
  });
}
BENCHMARK(BM_WorldAtArbitraryTick)->Iterations(2000);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
