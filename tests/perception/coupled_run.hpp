// SimRip — test harness: a tabletop scenario coupled to a live mental model through the head
// camera and perception (recorder/tabletop_source), with the plant's truth sampled beside the
// model's belief at every camera frame, for accuracy checks. The code under test never sees
// the truth; only this harness reads it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "plant/scenarios/tabletop_scenarios.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tabletop/tabletop_source.hpp"
#include "world/world.hpp"

namespace simrip::testing {

//! One moment: what the model believed and what was true.
struct CoupledSample {
  Tick tick = 0;
  WorldState belief;
  std::vector<ObjectTruth> truth;  //!< by plant object index
  Eigen::Vector3d user_head_truth;
};

struct CoupledRun {
  std::vector<PlantObjectSpec> specs;  //!< the true objects, by plant object index
  std::vector<CoupledSample> samples;  //!< every `sample_period` ticks
  std::vector<Event> events;
  std::vector<TickInput> inputs;       //!< inputs[k] drove the step into tick k + 1
  PerceptionCounts counts;
};

//! The true object nearest to where the model has `object` at `sample`, and how far it is
//! (-1 and 1e9 when the sample holds no truth).
inline std::pair<int, double> NearestTruth(const CoupledSample& sample, const ObjectState& object) {
  const Eigen::Vector3d believed(object.body.position[0], object.body.position[1], object.body.position[2]);
  int best = -1;
  double distance = 1e9;
  for (std::size_t i = 0; i < sample.truth.size(); ++i) {
    const double d = (sample.truth[i].position - believed).norm();
    if (d < distance) {
      distance = d;
      best = static_cast<int>(i);
    }
  }
  return {best, distance};
}

//! RunCoupled of a scene of the caller's own.
inline CoupledRun RunCoupledScene(const Scene& scene, std::uint64_t seed, double seconds, Tick sample_period = 10,
                                  const PerceptionConfig& config = {});

inline CoupledRun RunCoupled(const std::string& scenario, std::uint64_t seed, double seconds,
                             Tick sample_period = 10, const PerceptionConfig& config = {}) {
  return RunCoupledScene(BuiltInScene(scenario, seed).value(), seed, seconds, sample_period, config);
}

inline CoupledRun RunCoupledScene(const Scene& scene, std::uint64_t seed, double seconds, Tick sample_period,
                                  const PerceptionConfig& config) {
  const WorldModel model;
  // The plant in step with the model, so its truth can be read beside each tick.
  TabletopSource source(MakeSceneScenario(scene, seed), seed, model, {},
                        TabletopOptions{.perception = config, .plant_runs_ahead = false});
  World world(model);
  CoupledRun run;
  const PlantTruth truth(source.scenario().plant());
  for (int i = 0; i < truth.object_count(); ++i) run.specs.push_back(truth.object_spec(i));
  const Tick ticks = static_cast<Tick>(seconds / model.dt_seconds() + 0.5);
  for (Tick tick = 1; tick <= ticks; ++tick) {
    run.inputs.push_back(source.InputFor(tick, world));
    world.Step(run.inputs.back(), run.events);
    if (tick % sample_period != 0) continue;
    CoupledSample sample;
    sample.tick = tick;
    sample.belief = world.Save();
    sample.user_head_truth = truth.user_head();
    for (int i = 0; i < truth.object_count(); ++i) sample.truth.push_back(truth.object(i));
    run.samples.push_back(std::move(sample));
  }
  run.counts = source.perception().counts();
  return run;
}

}  // namespace simrip::testing
