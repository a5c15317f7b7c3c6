// SimRip tests — recording an episode in-process while keeping every live state to compare.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "recorder/recorder.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tabletop/scenario_recording.hpp"
#include "tests/temp_folder.hpp"
#include "world/codec.hpp"

namespace simrip::testing {

struct LiveEpisode {
  std::vector<Bytes> states;  //!< states[t]: the live world's encoded state at tick t
};

//! Records `ticks` ticks of inputs from `input_for`, which may read the live belief, into
//! `path`, finishing the episode.
inline LiveEpisode RecordWithLiveStates(const std::filesystem::path& path, Tick ticks,
                                        const std::function<TickInput(Tick, const World&)>& input_for,
                                        const RecorderOptions& options = {},
                                        const std::string& scenario = "test") {
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.options = options;
  auto writer = EpisodeWriter::Create(path, MetaFor(plan));
  if (!writer) throw std::runtime_error(writer.error().message);
  Recorder recorder(plan.model, **writer, options);
  LiveEpisode live;
  live.states.push_back(EncodeState(recorder.world().Save()));
  for (Tick tick = 1; tick <= ticks; ++tick) {
    if (!recorder.Step(input_for(tick, recorder.world()))) throw std::runtime_error("recording failed");
    live.states.push_back(EncodeState(recorder.world().Save()));
  }
  if (!recorder.Finish()) throw std::runtime_error("finishing failed");
  return live;
}

//! Any catalogued scenario, scripted or tabletop (whose truth is not written).
inline LiveEpisode RecordScenarioWithLiveStates(const std::filesystem::path& path, const std::string& name,
                                                std::uint64_t seed, Tick ticks) {
  auto source = MakeInputSource(name, seed, WorldModel{}, {});
  return RecordWithLiveStates(
      path, ticks, [&](Tick tick, const World& belief) { return source->InputFor(tick, belief); }, {}, name);
}

}  // namespace simrip::testing
