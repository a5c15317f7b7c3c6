// SimRip bench — a recorded `reference` episode shared by the query benchmarks, made once and
// kept in the temporary directory (SIMRIP_BENCH_SECONDS sets its length, default one hour).
#pragma once

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tabletop/scenario_recording.hpp"

namespace simrip::bench {

inline double EpisodeSeconds() {
  const char* text = std::getenv("SIMRIP_BENCH_SECONDS");
  return text != nullptr ? std::atof(text) : 3600.0;
}

inline std::filesystem::path ReferenceEpisode() {
  const double seconds = EpisodeSeconds();
  const auto path = std::filesystem::temp_directory_path() /
                    ("simrip-bench-reference-" + std::to_string(static_cast<long>(seconds)) + "s.db");
  if (std::filesystem::exists(path)) return path;
  RecordingPlan plan;
  plan.scenario = "reference";
  plan.ticks = static_cast<Tick>(seconds / plan.model.dt_seconds());
  const std::atomic<bool> never{false};
  const auto partial = path.string() + ".partial";
  std::filesystem::remove(partial);
  if (!RecordScenario(plan, partial, never)) throw std::runtime_error("could not record the bench episode");
  std::filesystem::rename(partial, path);
  return path;
}

}  // namespace simrip::bench
