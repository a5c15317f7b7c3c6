// SimRip — one soak tabletop in lock-step: its recording on a thread of its own, the robot's
// commands sent as a client sends them (POST /v1/commands through the server's handler, its
// objects resolved in the stored episode), and the episode and its truth read between them.
#pragma once

#include <atomic>
#include <filesystem>
#include <future>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "query/episode_queries.hpp"
#include "server/http_message.hpp"
#include "tabletop/robot_commands.hpp"
#include "tabletop/scenario_recording.hpp"

namespace simrip {

class SoakSession {
 public:
  //! Starts recording `scene` (seed `seed`) into `episode` in lock-step and waits until its
  //! script has played out; throws std::runtime_error when it cannot.
  SoakSession(const Scene& scene, std::uint64_t seed, const std::filesystem::path& episode);
  ~SoakSession();

  //! POST /v1/commands with `body`; returns once the robot has answered and time stands still.
  Response Command(const nlohmann::json& body);
  //! GET `target` (e.g. "/v1/objects?t=latest") from the episode as recorded so far.
  nlohmann::json Get(const std::string& target);
  RobotCommands& robot() { return robot_; }
  //! Waits until the recording has nothing to do and stands still (its latest tick committed).
  void AwaitIdle();
  //! Stops the recording and finishes the episode.
  void Finish();

 private:
  RobotCommands robot_{true};
  RecordingPlan plan_;
  std::atomic<bool> stop_{false};
  std::future<std::expected<Tick, StoreError>> recording_;
  std::unique_ptr<EpisodeQueries> queries_;
};

}  // namespace simrip
