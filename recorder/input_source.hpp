// SimRip — what drives a recording, one tick's input at a time: a script read open loop, or
// perception, which matches what it sees to the mental model's belief (closed loop).
#pragma once

#include <vector>

#include "schema/episode_rows.hpp"
#include "world/world.hpp"

namespace simrip {

class InputSource {
 public:
  virtual ~InputSource() = default;
  //! The input that drives the step into `tick` (1, 2, 3, ... in order); `belief` is the live
  //! mental model as the previous step left it.
  virtual TickInput InputFor(Tick tick, const World& belief) = 0;
  //! Whether nothing moves until something from outside arrives: the next tick would only let
  //! time pass (lock-step recording waits instead).
  virtual bool Idle() const { return false; }
  //! The robot's command log (rows begun or ended) for the ticks handed out since the last call.
  virtual std::vector<CommandRow> TakeCommandLog() { return {}; }
  //! Makes what the source itself writes durable (a tabletop's truth) before time stands still.
  virtual void Flush() {}
};

}  // namespace simrip
