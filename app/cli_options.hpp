// SimRip — what the recording commands share: from command-line values to a recording plan.
#pragma once

#include <cstdint>
#include <expected>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "query/episode_queries.hpp"
#include "server/http_server.hpp"

#include "tabletop/scenario_registry.hpp"
#include "tabletop/scenario_recording.hpp"

namespace simrip {

//! The longest episode a command will plan: about 115 days.
inline constexpr double kMaxEpisodeSeconds = 1e7;

//! A plan for `scenario` lasting `seconds`; without seconds, the scenario's own length, or
//! until stopped when `forever_by_default`. Fails with a one-line reason for an unknown scenario
//! or a length that is not a finite number of whole ticks up to kMaxEpisodeSeconds.
std::expected<RecordingPlan, std::string> PlanFor(const std::string& scenario, std::uint64_t seed,
                                                  std::optional<double> seconds, bool forever_by_default);

//! A plan for the scene file at `path`, as PlanFor (the default length is the scene's own).
//! Fails with one line naming the file, the field and the reason for a file that does not load.
std::expected<RecordingPlan, std::string> PlanForScene(const std::filesystem::path& path, std::uint64_t seed,
                                                       std::optional<double> seconds, bool forever_by_default);

//! "http://ADDR:PORT", with an IPv6 address in brackets.
std::string ServerUrl(const std::string& address, std::uint16_t port);

//! An episode file that is being recorded, answered over HTTP while it grows: what `demo` and
//! `ingest --serve` share. Open it, tell the queries it records, then Serve; the server goes
//! before the queries it answers from (member order).
struct LiveServer {
  //! Opens `db`, which must hold a committed tick, for queries. Fails with a one-line reason.
  static std::expected<LiveServer, std::string> Open(const std::filesystem::path& db);
  //! Serves the queries on `bind`:`port` (0: a free one) and sets `url`.
  std::expected<void, std::string> Serve(const std::string& bind, std::uint16_t port, const HttpServerConfig& config = {});

  std::unique_ptr<EpisodeQueries> queries;
  std::unique_ptr<HttpServer> server;
  std::string url;  //!< "http://ADDR:PORT" with the bound port
};

}  // namespace simrip
