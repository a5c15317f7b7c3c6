#include "tabletop/episode_replay.hpp"

#include "plant/scenarios/scene_file.hpp"
#include "plant/truth_log.hpp"
#include "schema/episode_store.hpp"
#include "tabletop/command_log.hpp"
#include "tabletop/scenario_registry.hpp"
#include "world/codec.hpp"

namespace simrip {
namespace {

//! What the episode ran: a built-in scenario by its name (its scene is made from the seed), a
//! scene file's tabletop from the scene its truth file keeps (or, in an episode older than
//! that, the episode's own scene column).
std::expected<void, std::string> SetTabletop(const std::filesystem::path& episode, const EpisodeMeta& meta,
                                             RecordingPlan& plan) {
  plan.scenario = meta.scenario;
  if (meta.scene_file.empty() && FindScenario(meta.scenario) != nullptr) return {};
  const std::filesystem::path truth = TruthPathFor(episode);
  const std::string json = SceneInTruth(truth).value_or(meta.scene);
  if (json.empty()) {
    return std::unexpected("scenario '" + meta.scenario + "' is not built in, and its scene is kept in the truth file " +
                           truth.string() + ", which is missing or keeps none");
  }
  auto scene = ParseScene(json, meta.scenario);
  if (!scene) return std::unexpected("its scene does not read back: " + scene.error().message());
  plan.scene = std::move(*scene);
  plan.scene_file = meta.scene_file;
  return {};
}

}  // namespace

std::expected<RecordingPlan, std::string> ReplayPlanFor(const std::filesystem::path& episode) {
  auto reader = EpisodeReader::Open(episode);
  if (!reader) return std::unexpected(reader.error().message);
  const EpisodeMeta& meta = (*reader)->meta();
  const std::string where = episode.string() + ": ";
  RecordingPlan plan;
  plan.seed = meta.seed;
  if (auto set = SetTabletop(episode, meta, plan); !set) return std::unexpected(where + set.error());
  auto model = DecodeModel(meta.model);
  if (!model) return std::unexpected(where + "its model does not decode: " + model.error());
  plan.model = *model;
  plan.options.keyframe_period = meta.keyframe_period;
  plan.options.track_period = meta.track_period;
  plan.ticks = (*reader)->LatestTick();
  if (plan.ticks <= 0) return std::unexpected(where + "no tick is committed yet; nothing to replay");
  auto schedule = ScheduleFromLog((*reader)->Commands());
  if (!schedule) return std::unexpected(where + "its command log is damaged: " + schedule.error());
  plan.replay = std::move(*schedule);
  return plan;
}

}  // namespace simrip
