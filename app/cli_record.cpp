// SimRip — `simrip record`: a scripted scenario, a scene file or a replay of an episode's
// command log, headless and as fast as it runs, into a file.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "tabletop/episode_replay.hpp"
#include "tabletop/scenario_recording.hpp"
#include "app/cli_commands.hpp"
#include "app/cli_options.hpp"
#include "app/stop_signal.hpp"

namespace simrip {
namespace {

struct RecordArgs {
  std::string scenario;
  std::string scene;
  std::string replay;
  std::string out;
  std::optional<double> seconds;
  std::uint64_t seed = 1;
};

int Record(const RecordArgs& args) {
  InstallStopSignal();
  const int sources = !args.scenario.empty() + !args.scene.empty() + !args.replay.empty();
  if (sources != 1) {
    std::cerr << "simrip record: give one of --scenario NAME, --scene FILE or --replay EPISODE\n";
    return kExitUsage;
  }
  const auto plan = !args.replay.empty() ? ReplayPlanFor(args.replay)
                    : args.scene.empty() ? PlanFor(args.scenario, args.seed, args.seconds, false)
                                         : PlanForScene(args.scene, args.seed, args.seconds, false);
  if (!plan) {
    std::cerr << "simrip record: " << plan.error() << "\n";
    return kExitUsage;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto recorded = RecordScenario(*plan, args.out, StopRequested());
  if (!recorded) {
    std::cerr << "simrip record: " << recorded.error().message << "\n";
    return kExitFailure;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double episode = static_cast<double>(*recorded) * plan->model.dt_seconds();
  std::printf("recorded %s: %lld ticks (%.2f s of episode) in %.2f s, %.0fx real time\n", args.out.c_str(),
              static_cast<long long>(*recorded), episode, wall, wall > 0 ? episode / wall : 0.0);
  return kExitOk;
}

}  // namespace

void AddRecordCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command =
      app.add_subcommand("record", "Run a scripted scenario or a scene file headless, as fast as it can, into FILE");
  auto args = std::make_shared<RecordArgs>();
  CLI::Option* scenario = command->add_option("--scenario", args->scenario, "built-in scenario (see `simrip scenarios`)");
  command->add_option("--scene", args->scene, "a tabletop of your own: a scene file (docs/SCENES.md)")
      ->excludes(scenario);
  CLI::Option* replay = command->add_option(
      "--replay", args->replay,
      "an episode to record again: its scenario or scene, seed and length, with its command log replayed tick for tick");
  command->add_option("--out", args->out, "the new episode file (must not exist)")->required();
  command->add_option("--seconds", args->seconds, "episode length; default: the scenario's own")->excludes(replay);
  command->add_option("--seed", args->seed, "scenario seed: the same seed gives the same episode")
      ->check(CLI::NonNegativeNumber)
      ->excludes(replay);
  command->callback([&run, args] { run = [args] { return Record(*args); }; });
}

}  // namespace simrip
