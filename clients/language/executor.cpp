// SimRip — executing plans through POST /v1/commands.
#include "clients/language/executor.hpp"

#include <chrono>
#include <cstdint>
#include <thread>

namespace simrip::language {
namespace {

//! After a look, how long the client waits at most for the vision to report the object again.
constexpr auto kSeeTimeout = std::chrono::seconds(5);
//! In lock-step, how much episode time each of those waits lets pass, and how many at most.
constexpr double kLockStepWait = 0.1;
constexpr int kLockStepWaits = 50;

//! Whether the server's episode time passes only when a client lets it (simrip demo --lock-step).
bool LockStep(ApiClient& api) {
  const auto health = api.Get("/v1/health");
  return health && health->value("clock", std::string()) == "lock_step";
}

//! Waits until the model has seen `id` after episode time `after` (the look's end): vision
//! reports nothing while the head moves, and the objecter needs a few frames to confirm. In
//! lock-step, time passes only as the client asks: it waits in steps of kLockStepWait.
void WaitUntilSeen(ApiClient& api, const std::string& id, double after, bool lock_step) {
  const auto deadline = std::chrono::steady_clock::now() + kSeeTimeout;
  for (int waits = 0; lock_step ? waits < kLockStepWaits : std::chrono::steady_clock::now() < deadline; ++waits) {
    auto object = api.Get("/v1/objects/" + id + "?t=latest");
    if (!object || object->value("status", std::string()) == "gone") return;
    if (object->value("status", std::string()) == "visible" && object->value("last_seen", 0.0) > after) return;
    if (!lock_step) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } else if (!api.Post("/v1/commands", {{"action", "wait"}, {"seconds", kLockStepWait}})) {
      return;
    }
  }
}

//! Waits until the server answers for `tick`: a command is answered once the model has its
//! outcome, which the store commits a few ticks later, so what follows must not read before it.
void WaitForTick(ApiClient& api, std::int64_t tick) {
  const auto deadline = std::chrono::steady_clock::now() + kSeeTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    auto world = api.Get("/v1/world?t=latest");
    if (!world || world->value("tick", std::int64_t{0}) >= tick) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

std::vector<StepResult> Execute(ApiClient& api, const std::vector<PlanStep>& steps) {
  std::vector<StepResult> results;
  const bool lock_step = !steps.empty() && LockStep(api);
  for (const PlanStep& step : steps) {
    StepResult result{step, false, nullptr, {}};
    auto answer = api.Post("/v1/commands", step.command);
    if (!answer) {
      result.outcome = {{"status", answer.error().status}, {"code", answer.error().code}, {"message", answer.error().message}};
      result.reason = answer.error().message;
    } else {
      result.outcome = *answer;
      result.succeeded = answer->value("outcome", std::string()) == "succeeded";
      if (!result.succeeded) result.reason = answer->value("reason", std::string("the robot could not do it"));
    }
    if (answer && answer->contains("tick")) WaitForTick(api, (*answer)["tick"].get<std::int64_t>());
    if (result.succeeded && step.command.value("action", std::string()) == "look_at" && step.command.contains("object")) {
      WaitUntilSeen(api, step.command["object"].get<std::string>(), answer->value("t_end", 0.0), lock_step);
    }
    const bool stop = !result.succeeded && !step.optional;
    results.push_back(std::move(result));
    if (stop) break;
  }
  return results;
}

bool AllSucceeded(const std::vector<StepResult>& results, std::size_t planned) {
  if (results.size() != planned) return false;
  for (const StepResult& r : results) {
    if (!r.succeeded && !r.step.optional) return false;
  }
  return true;
}

}  // namespace simrip::language
