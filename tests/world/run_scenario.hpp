// SimRip tests — stepping a world through a scripted scenario, keeping what each tick gave.
#pragma once

#include <string>
#include <vector>

#include "world/codec.hpp"
#include "tabletop/scenario_registry.hpp"
#include "world/world.hpp"

namespace simrip::testing {

struct Run {
  std::vector<TickInput> inputs;  //!< inputs[k] drove the step into tick k+1
  std::vector<Bytes> states;      //!< states[k] is the encoded state at tick k (states[0]: empty)
  std::vector<Event> events;
};

inline Run RunScenario(const std::string& name, std::uint64_t seed, Tick ticks,
                       const WorldModel& model = WorldModel{}) {
  Run run;
  World world(model);
  auto script = MakeScriptedScenario(name, seed, model);
  run.states.push_back(EncodeState(world.Save()));
  for (Tick tick = 1; tick <= ticks; ++tick) {
    run.inputs.push_back(script->InputFor(tick));
    world.Step(run.inputs.back(), run.events);
    run.states.push_back(EncodeState(world.Save()));
  }
  return run;
}

}  // namespace simrip::testing

namespace simrip::testing {

//! A 3 cm, 100 g red object appearing at rest at `position`.
inline Observation Appear(Shape shape, const Vec3& position) {
  Observation o;
  o.kind = ObservationKind::kAppear;
  o.properties = {shape, 0.03, {0.06, 0.06, 0.06}, {"red", {200, 30, 30}}, 0.1};
  o.position = position;
  return o;
}

}  // namespace simrip::testing
