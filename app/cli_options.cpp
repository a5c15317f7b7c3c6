#include "app/cli_options.hpp"

#include <cmath>

#include "plant/scenarios/scene_file.hpp"

namespace simrip {
namespace {

//! Sets the plan's length: `seconds`, else `default_seconds`, or until stopped when
//! `forever_by_default`.
std::expected<RecordingPlan, std::string> WithLength(RecordingPlan plan, std::optional<double> seconds,
                                                     double default_seconds, bool forever_by_default) {
  if (!seconds && forever_by_default) return plan;  // ticks = 0: until stopped
  const double length = seconds.value_or(default_seconds);
  const double dt = plan.model.dt_seconds();
  if (!std::isfinite(length) || length < dt || length > kMaxEpisodeSeconds) {
    return std::unexpected("--seconds must be between " + std::to_string(dt) + " (one tick) and " +
                           std::to_string(static_cast<long>(kMaxEpisodeSeconds)));
  }
  plan.ticks = static_cast<Tick>(std::llround(length / dt));
  return plan;
}

}  // namespace

std::expected<RecordingPlan, std::string> PlanFor(const std::string& scenario, std::uint64_t seed,
                                                  std::optional<double> seconds, bool forever_by_default) {
  const ScenarioInfo* info = nullptr;
  std::string names;
  for (const CatalogEntry& candidate : ScenarioCatalog()) {
    if (candidate.info.name == scenario) info = &candidate.info;
    names += (names.empty() ? "" : ", ") + candidate.info.name;
  }
  if (info == nullptr) return std::unexpected("unknown scenario '" + scenario + "'; choose one of: " + names);
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.seed = seed;
  return WithLength(std::move(plan), seconds, info->default_seconds, forever_by_default);
}

std::expected<RecordingPlan, std::string> PlanForScene(const std::filesystem::path& path, std::uint64_t seed,
                                                       std::optional<double> seconds, bool forever_by_default) {
  std::expected<Scene, SceneError> scene = LoadSceneFile(path);
  if (!scene) {
    std::string reason = path.string();
    reason.append(": ").append(scene.error().message());
    return std::unexpected(reason);
  }
  RecordingPlan plan;
  plan.scenario = scene->name;
  plan.seed = seed;
  plan.scene_file = path.filename().string();
  const double default_seconds = scene->seconds;
  plan.scene = std::move(*scene);
  return WithLength(std::move(plan), seconds, default_seconds, forever_by_default);
}

std::expected<LiveServer, std::string> LiveServer::Open(const std::filesystem::path& db) {
  auto queries = EpisodeQueries::Open(db);
  if (!queries) return std::unexpected(queries.error().message);
  LiveServer live;
  live.queries = std::move(*queries);
  return live;
}

std::expected<void, std::string> LiveServer::Serve(const std::string& bind, std::uint16_t port,
                                                   const HttpServerConfig& config) {
  server = std::make_unique<HttpServer>(*queries, config);
  const auto bound = server->Start(bind, port);
  if (!bound) return std::unexpected(bound.error());
  url = ServerUrl(bind, *bound);
  return {};
}

std::string ServerUrl(const std::string& address, std::uint16_t port) {
  const bool ipv6 = address.find(':') != std::string::npos;
  return "http://" + (ipv6 ? "[" + address + "]" : address) + ":" + std::to_string(port);
}

}  // namespace simrip
