// SimRip — the plant's side of a tabletop recording, tick by tick: the head camera's frame
// (taken before the plant steps into the tick), the plant's 5 ms steps, the sensors after
// them, and the truth log. The plant never hears of the mental model, so it may run ahead on
// the second core while perception and the world work on earlier ticks: what it produces is
// the same either way, only sooner.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "plant/head_camera.hpp"
#include "plant/scenarios/tabletop_scenario.hpp"
#include "plant/truth_log.hpp"
#include "tabletop/robot_commands.hpp"
#include "world/types.hpp"

namespace simrip {

//! What the plant gives one world tick.
struct PlantTick {
  std::optional<CameraFrame> frame;  //!< on camera ticks: the image before the plant stepped
  Proprioception at_frame;           //!< the sensors when that frame was taken
  Proprioception sensed;             //!< the sensors after stepping into the tick
  std::vector<RobotAct> grip_changes;      //!< an object grasped or let go during the tick, mid-command
  std::optional<FinishedCommand> command;  //!< a client's command that finished during the tick
  std::vector<CommandRow> log;             //!< the command log's rows that began or ended in it
};

class PlantFeed {
 public:
  //! `truth` and `commands` may be null. With `run_ahead` a thread of its own keeps up to
  //! `kAhead` ticks ready; clients' commands are picked up as each tick is produced.
  PlantFeed(TabletopScenario& scenario, HeadCamera& camera, TruthLog* truth, std::int64_t steps_per_tick,
            bool run_ahead, RobotCommands* commands = nullptr);
  ~PlantFeed();
  PlantFeed(const PlantFeed&) = delete;
  PlantFeed& operator=(const PlantFeed&) = delete;

  static constexpr std::size_t kAhead = 20;  //!< ticks the plant may run ahead: two camera frames, bounded memory

  //! The next tick's (1, 2, 3, ... in order). Rethrows what the plant's side threw.
  PlantTick Next();
  //! With the plant in step, before time stands still: the truth at the last tick produced,
  //! committed, so a reader finds the state the robot stopped in.
  void Settle();

 private:
  PlantTick Produce();
  void RunAhead();

  TabletopScenario& scenario_;
  HeadCamera& camera_;
  TruthLog* truth_;
  RobotCommands* commands_;
  std::int64_t steps_per_tick_;
  Tick produced_ = 0;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<PlantTick> ready_;
  std::exception_ptr failure_;
  bool stopping_ = false;
  std::thread ahead_;  //!< last: started once everything above exists
};

}  // namespace simrip
