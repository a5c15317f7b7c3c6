// SimRip — deterministic scripted scenarios that feed the mental model directly, for tests and
// benchmarks of the store and the queries: no plant, no sensing. Same seed, same inputs. Their
// names, descriptions and lengths are in the one scenario registry (tabletop/scenario_registry.hpp).
#pragma once

#include <cstdint>
#include <memory>

#include "world/tick_input.hpp"
#include "world/world_model.hpp"

namespace simrip {

class ScriptedScenario {
 public:
  virtual ~ScriptedScenario() = default;
  //! The input that drives the step into `tick`; call with ticks 1, 2, 3, ... in order.
  virtual TickInput InputFor(Tick tick) = 0;
};

//! `reference`: 20 objects, one pushed every 0.5 s, the arm moving, the user changing seat.
std::unique_ptr<ScriptedScenario> MakeReferenceScript(std::uint64_t seed, const WorldModel& model);
//! `bounce`: six balls thrown onto the table roll, collide and come to rest.
std::unique_ptr<ScriptedScenario> MakeBounceScript(std::uint64_t seed, const WorldModel& model);
//! `leave_return`: a ball rolls out of view, is simulated unseen, and rolls back.
std::unique_ptr<ScriptedScenario> MakeLeaveReturnScript(std::uint64_t seed, const WorldModel& model);

}  // namespace simrip
