#include "tabletop/plant_feed.hpp"

namespace simrip {
namespace {

constexpr Tick kTruthPeriod = 10;   //!< ticks between truth samples: 10 Hz, as the track
constexpr Tick kTruthCommit = 100;  //!< ticks between truth commits: as the episode's

}  // namespace

PlantFeed::PlantFeed(TabletopScenario& scenario, HeadCamera& camera, TruthLog* truth, std::int64_t steps_per_tick,
                     bool run_ahead, RobotCommands* commands)
    : scenario_(scenario), camera_(camera), truth_(truth), commands_(commands), steps_per_tick_(steps_per_tick) {
  if (run_ahead) ahead_ = std::thread([this] { RunAhead(); });
}

PlantFeed::~PlantFeed() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (ahead_.joinable()) ahead_.join();
}

PlantTick PlantFeed::Produce() {
  PlantTick out;
  const Tick tick = ++produced_;
  if (camera_.Due(scenario_.step_count())) {
    out.frame = camera_.Capture(scenario_.plant(), scenario_.step_count());
    out.at_frame = scenario_.sensors();
  }
  if (commands_) commands_->Drain(scenario_, tick);
  for (std::int64_t i = 0; i < steps_per_tick_; ++i) scenario_.Step();
  out.sensed = scenario_.sensors();
  if (commands_) {
    out.command = commands_->TakeFinished();
    out.grip_changes = commands_->TakeGripChanges(scenario_);
    out.log = commands_->TakeLog();
  }
  if (truth_ && tick % kTruthPeriod == 0) truth_->WriteState(scenario_.plant(), tick);
  if (truth_ && tick % kTruthCommit == 0) truth_->Commit();
  return out;
}

void PlantFeed::Settle() {
  if (truth_ == nullptr) return;
  if (produced_ % kTruthPeriod != 0) truth_->WriteState(scenario_.plant(), produced_);
  truth_->Commit();
}

void PlantFeed::RunAhead() {
  try {
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return stopping_ || ready_.size() < kAhead; });
        if (stopping_) return;
      }
      PlantTick tick = Produce();
      {
        std::lock_guard lock(mutex_);
        ready_.push_back(std::move(tick));
      }
      changed_.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    failure_ = std::current_exception();
    changed_.notify_all();
  }
}

PlantTick PlantFeed::Next() {
  if (!ahead_.joinable()) return Produce();
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !ready_.empty() || failure_; });
  if (ready_.empty()) std::rethrow_exception(failure_);
  PlantTick tick = std::move(ready_.front());
  ready_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return tick;
}

}  // namespace simrip
