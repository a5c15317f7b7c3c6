#include "soak/soak_session.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "server/handler.hpp"

namespace simrip {
namespace {

constexpr auto kIdleTimeout = std::chrono::seconds(300);  //!< a bound for a hang, never a pace

}  // namespace

SoakSession::SoakSession(const Scene& scene, std::uint64_t seed, const std::filesystem::path& episode) {
  plan_.scenario = scene.name;
  plan_.scene = scene;
  plan_.seed = seed;
  plan_.lock_step = true;
  plan_.commands = &robot_;
  recording_ = std::async(std::launch::async, [this, episode] { return RecordScenario(plan_, episode, stop_); });
  AwaitIdle();
  auto queries = EpisodeQueries::Open(episode);
  if (!queries) throw std::runtime_error(queries.error().message);
  queries_ = std::move(*queries);
}

SoakSession::~SoakSession() { Finish(); }

void SoakSession::AwaitIdle() {
  const auto deadline = std::chrono::steady_clock::now() + kIdleTimeout;
  while (!robot_.Idle()) {
    if (recording_.wait_for(std::chrono::milliseconds(2)) == std::future_status::ready) {
      const auto done = recording_.get();
      throw std::runtime_error(done ? "the recording ended early" : "the recording failed: " + done.error().message);
    }
    if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("the recording never stood still");
  }
}

Response SoakSession::Command(const nlohmann::json& body) {
  HandlerOptions options;
  options.commands = &robot_;
  Response response = Handle(Request{"POST", "/v1/commands", body.dump()}, *queries_, options);
  AwaitIdle();
  return response;
}

nlohmann::json SoakSession::Get(const std::string& target) {
  const Response response = Handle(Request{"GET", target, ""}, *queries_);
  if (response.status != 200) throw std::runtime_error("GET " + target + ": " + response.body);
  return nlohmann::json::parse(response.body);
}

void SoakSession::Finish() {
  stop_ = true;
  if (recording_.valid()) recording_.get();
}

}  // namespace simrip
