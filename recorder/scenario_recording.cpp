#include "recorder/scenario_recording.hpp"

#include <chrono>
#include <cstdio>
#include <random>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "plant/scenarios/scene_file.hpp"
#include "plant/scenarios/tabletop_scenarios.hpp"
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

//! Eight hex digits from the system's entropy: two recordings of one scenario and seed in the
//! same second still get distinct ids, so a library can serve both.
std::string RandomSuffix() {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", std::random_device()());
  return text;
}

//! The tabletop the plan runs, as scene JSON; empty for a scripted scenario.
std::string SceneJsonOf(const RecordingPlan& plan) {
  if (plan.scene) return SceneToJson(*plan.scene);
  const std::optional<Scene> built_in = BuiltInScene(plan.scenario, plan.seed);
  return built_in ? SceneToJson(*built_in) : std::string();
}

}  // namespace

EpisodeMeta MetaFor(const RecordingPlan& plan) {
  EpisodeMeta meta;
  meta.episode_id = plan.scenario;
  meta.episode_id.append("-s").append(std::to_string(plan.seed)).append("-").append(UtcStamp("%Y%m%dT%H%M%SZ"));
  meta.episode_id.append("-").append(RandomSuffix());
  meta.scene = SceneJsonOf(plan);
  meta.scene_file = plan.scene_file;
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
  const CatalogEntry* entry = plan.scene ? nullptr : FindScenario(plan.scenario);
  if (!plan.scene && entry == nullptr) throw std::invalid_argument("unknown scenario " + plan.scenario);
  const bool tabletop = plan.scene || entry->tabletop;
  const std::filesystem::path truth = tabletop ? TruthPathFor(out) : std::filesystem::path();
  if (!truth.empty() && std::filesystem::exists(truth)) {
    return std::unexpected(StoreError{StoreError::Code::kExists,
                                      truth.string() + ": already exists; refusing to overwrite ground truth, choose a new path"});
  }
  auto writer = EpisodeWriter::Create(out, MetaFor(plan));
  if (!writer) return std::unexpected(writer.error());
  auto script = plan.scene ? MakeSceneSource(*plan.scene, plan.seed, plan.model, truth, plan.commands)
                           : MakeInputSource(plan.scenario, plan.seed, plan.model, truth, plan.commands);
  Recorder recorder(plan.model, **writer, plan.options);
  const auto start = std::chrono::steady_clock::now();
  Tick reported = 0;
  for (Tick tick = 1; (plan.ticks == 0 || tick <= plan.ticks) && !stop.load(); ++tick) {
    // Each deadline from the start's whole ticks, so rounding never accumulates over an episode.
    if (plan.real_time) {
      const std::chrono::duration<double, std::nano> due = tick * plan.model.dt / plan.pace;
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(due));
    }
    if (auto stepped = recorder.Step(script->InputFor(tick, recorder.world())); !stepped) return std::unexpected(stepped.error());
    if (on_commit && recorder.committed_tick() != reported) on_commit(reported = recorder.committed_tick());
  }
  if (auto finished = recorder.Finish(); !finished) return std::unexpected(finished.error());
  if (on_commit) on_commit(recorder.committed_tick());
  return recorder.committed_tick();
}

}  // namespace simrip
