// SimRip — the mental model: an ODE world stepped by sensed inputs, saved and restored exactly.
#pragma once

#include <memory>
#include <vector>

#include "world/event.hpp"
#include "world/tick_input.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! One ODE world. Each World owns its ODE threading implementation, so two worlds may step in
//! two threads at once; the steps that consume ODE's global generator are serialised inside.
class World {
 public:
  explicit World(const WorldModel& model);  //!< an empty table at tick 0
  World(const WorldModel& model, const WorldState& state);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  //! Applies one tick's input and advances one tick; appends what it noticed to `events`.
  void Step(const TickInput& input, std::vector<Event>& events);

  //! The full state: restoring it into any world of the same model continues identically.
  WorldState Save() const;
  void Restore(const WorldState& state);

  Tick tick() const;
  const WorldModel& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simrip
