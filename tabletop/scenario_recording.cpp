#include "tabletop/scenario_recording.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "plant/truth_log.hpp"
#include "recorder/episode_meta.hpp"
#include "tabletop/scenario_registry.hpp"

namespace simrip {
namespace {

//! Lock-step: waits while `source` is idle for a client's command; false when there can be none
//! (no robot, or it closed) or `stop` came first.
bool AwaitWork(const InputSource& source, RobotCommands* commands, const std::atomic<bool>& stop) {
  while (source.Idle()) {
    if (commands == nullptr || !commands->AwaitPosted(stop)) return false;
  }
  return true;
}

}  // namespace

EpisodeMeta MetaFor(const RecordingPlan& plan) {
  EpisodeMeta meta = NewEpisodeMeta(plan.scenario, plan.seed, plan.model, plan.options);
  meta.scene_file = plan.scene_file;  // the layout itself is truth: the truth file keeps it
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
  RobotCommands replayed;
  RobotCommands* commands = plan.commands != nullptr ? plan.commands : &replayed;
  if (plan.replay) commands->Replay(*plan.replay);
  auto script = plan.scene ? MakeSceneSource(*plan.scene, plan.seed, plan.model, truth, commands, plan.lock_step)
                           : MakeInputSource(plan.scenario, plan.seed, plan.model, truth, commands, plan.lock_step);
  Recorder recorder(plan.model, **writer, plan.options);
  const auto start = std::chrono::steady_clock::now();
  Tick reported = 0;
  for (Tick tick = 1; (plan.ticks == 0 || tick <= plan.ticks) && !stop.load(); ++tick) {
    if (plan.lock_step && script->Idle()) {
      script->Flush();
      if (auto flushed = recorder.Flush(); !flushed) return std::unexpected(flushed.error());
      if (on_commit) on_commit(reported = recorder.committed_tick());
      if (!AwaitWork(*script, plan.commands, stop)) break;
    }
    // Each deadline from the start's whole ticks, so rounding never accumulates over an episode.
    if (plan.real_time && !plan.lock_step) {
      const std::chrono::duration<double, std::nano> due = tick * plan.model.dt / plan.pace;
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(due));
    }
    const TickInput input = script->InputFor(tick, recorder.world());
    for (const CommandRow& row : script->TakeCommandLog()) recorder.LogCommand(row);
    if (auto stepped = recorder.Step(input); !stepped) return std::unexpected(stepped.error());
    if (on_commit && recorder.committed_tick() != reported) on_commit(reported = recorder.committed_tick());
  }
  // The plant stops and its truth file closes before the episode says it is finished, so a
  // finished episode's truth is complete and nothing of the recording runs on after it.
  script.reset();
  if (auto finished = recorder.Finish(); !finished) return std::unexpected(finished.error());
  if (on_commit) on_commit(recorder.committed_tick());
  return recorder.committed_tick();
}

}  // namespace simrip
