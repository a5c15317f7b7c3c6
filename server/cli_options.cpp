#include "server/cli_options.hpp"

#include <cmath>

namespace simrip {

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
  if (!seconds && forever_by_default) return plan;  // ticks = 0: until stopped
  const double length = seconds.value_or(info->default_seconds);
  const double dt = plan.model.dt_seconds();
  if (!std::isfinite(length) || length < dt || length > kMaxEpisodeSeconds) {
    return std::unexpected("--seconds must be between " + std::to_string(dt) + " (one tick) and " +
                           std::to_string(static_cast<long>(kMaxEpisodeSeconds)));
  }
  plan.ticks = static_cast<Tick>(std::llround(length / dt));
  return plan;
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
