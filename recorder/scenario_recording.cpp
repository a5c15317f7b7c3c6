#include "recorder/scenario_recording.hpp"

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "plant/truth_log.hpp"
#include "recorder/scenario_catalog.hpp"
#include "world/codec.hpp"

namespace simrip {
namespace {

std::string UtcStamp(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}

}  // namespace

EpisodeMeta MetaFor(const RecordingPlan& plan) {
  EpisodeMeta meta;
  meta.episode_id = plan.scenario + "-s" + std::to_string(plan.seed) + "-" + UtcStamp("%Y%m%dT%H%M%SZ");
  meta.scenario = plan.scenario;
  meta.seed = plan.seed;
  meta.software_version = SIMRIP_VERSION;
  meta.started_at = UtcStamp("%Y-%m-%dT%H:%M:%SZ");
  meta.dt_ns = plan.model.dt.count();
  meta.keyframe_period = plan.options.keyframe_period;
  meta.track_period = plan.options.track_period;
  meta.model = EncodeModel(plan.model);
  return meta;
}

std::expected<Tick, StoreError> RecordScenario(const RecordingPlan& plan, const std::filesystem::path& out,
                                               const std::atomic<bool>& stop,
                                               const std::function<void(Tick)>& on_commit) {
  const CatalogEntry* entry = FindScenario(plan.scenario);
  if (entry == nullptr) throw std::invalid_argument("unknown scenario " + plan.scenario);
  const std::filesystem::path truth = entry->tabletop ? TruthPathFor(out) : std::filesystem::path();
  if (!truth.empty() && std::filesystem::exists(truth)) {
    return std::unexpected(StoreError{StoreError::Code::kExists,
                                      truth.string() + ": already exists; refusing to overwrite ground truth, choose a new path"});
  }
  auto writer = EpisodeWriter::Create(out, MetaFor(plan));
  if (!writer) return std::unexpected(writer.error());
  auto script = MakeInputSource(plan.scenario, plan.seed, plan.model, truth, plan.commands);
  Recorder recorder(plan.model, **writer, plan.options);
  const auto start = std::chrono::steady_clock::now();
  Tick reported = 0;
  for (Tick tick = 1; (plan.ticks == 0 || tick <= plan.ticks) && !stop.load(); ++tick) {
    if (plan.real_time) std::this_thread::sleep_until(start + tick * plan.model.dt);
    if (auto stepped = recorder.Step(script->InputFor(tick, recorder.world())); !stepped) return std::unexpected(stepped.error());
    if (on_commit && recorder.committed_tick() != reported) on_commit(reported = recorder.committed_tick());
  }
  if (auto finished = recorder.Finish(); !finished) return std::unexpected(finished.error());
  if (on_commit) on_commit(recorder.committed_tick());
  return recorder.committed_tick();
}

}  // namespace simrip
