// SimRip bench — the language client from utterance to plan over HTTP on loopback, against
// the server SIMRIP_SERVER names (bench/language_plan.sh starts one over a recorded grounding
// episode). Planning only: no command is sent, so robot motion and weighing are excluded, as
// the target (≤ 20 ms at p50) asks. Each iteration is a fresh utterance: the client re-reads
// the world for each, as it must when the world may have moved.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/language/api_client.hpp"
#include "clients/language/conversation.hpp"

namespace {

using simrip::language::ApiClient;
using simrip::language::Conversation;
using simrip::language::Reply;

std::string Server() {
  const char* server = std::getenv("SIMRIP_SERVER");
  if (server == nullptr) throw std::runtime_error("set SIMRIP_SERVER to a running server's URL (bench/language_plan.sh does)");
  return server;
}

void PlanUtterance(benchmark::State& state, const std::string& utterance) {
  ApiClient api(Server());
  Conversation conversation(api, /*act=*/false);
  std::vector<double> ms;
  const std::size_t requests_before = api.requests();
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Reply reply = conversation.Say(utterance);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (reply.status == Reply::Status::kFailed || reply.status == Reply::Status::kNotUnderstood) {
      state.SkipWithError(reply.english.c_str());
      return;
    }
    benchmark::DoNotOptimize(reply);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["requests"] = static_cast<double>(api.requests() - requests_before) / static_cast<double>(ms.size());
  state.counters["p50_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
  state.counters["vs_20ms"] = ms[ms.size() / 2] / 20.0;  // the target's ceiling: below 1 meets it
}

//! The ceiling: one round trip of the cheapest request on the same connection and server.
void HealthRoundTrip(benchmark::State& state) {
  ApiClient api(Server());
  std::vector<double> ms;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    auto health = api.Get("/v1/health");
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!health) {
      state.SkipWithError(health.error().message.c_str());
      return;
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["p50_ms"] = ms[ms.size() / 2];
}
BENCHMARK(HealthRoundTrip)->Unit(benchmark::kMillisecond)->MinTime(1.0);

const char* const kUtterances[] = {
    "touch the heavy blue block that was on my left",
    "touch the blue ball",
    "pick up the red block and put it next to the green ball",
    "where was the blue ball 5 seconds ago",
    "what is on my left",
    "how many blue blocks are there",
    "if there is a green ball, touch it",
    "pick up the red block — no — the blue ball",
    "put the blue ball between the red block and the green ball",
    "what were you holding at the start",
};

const bool kRegistered = [] {
  for (const char* utterance : kUtterances) {
    benchmark::RegisterBenchmark(utterance, [utterance](benchmark::State& state) { PlanUtterance(state, utterance); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
