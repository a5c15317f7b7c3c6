// SimRip — `simrip demo`: the main job. A scenario (by default the simulated tabletop's
// glance_and_drag, perceived through the head camera) or a scene file recorded live at real time into
// an episode file while the server answers queries over it; Ctrl-C stops both cleanly.
#include <filesystem>
#include <future>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include <unistd.h>

#include "query/episode_queries.hpp"
#include "tabletop/robot_commands.hpp"
#include "app/cli_commands.hpp"
#include "app/cli_options.hpp"
#include "server/http_server.hpp"
#include "app/stop_signal.hpp"

namespace simrip {
namespace {

struct DemoArgs {
  std::uint16_t port = 8080;
  std::string db;
  std::string scenario = "glance_and_drag";
  std::string scene;  //!< a scene file, instead of the scenario
  std::uint64_t seed = 1;
  std::optional<double> seconds;
  double pace = 1.0;  //!< episode seconds per wall-clock second
  bool lock_step = false;  //!< time passes only while the robot acts or a client waits
};

void PrintTour(const std::string& url, const std::string& db, bool robot) {
  std::cout << "listening on " << url << "\n"
            << "recording into " << db << " (Ctrl-C stops; the episode stays intact)\n"
            << "open " << url << "/ in a browser for the inspector page, or try:\n"
            << "  curl " << url << "/v1/health\n"
            << "  curl '" << url << "/v1/objects?t=latest'\n"
            << "  curl '" << url << "/v1/objects/o1?t=2.5'\n"
            << "  curl '" << url << "/v1/objects/o1/track?from=0&to=5&step=0.5'\n"
            << "  curl '" << url << "/v1/world?t=latest'\n"
            << "  curl '" << url << "/v1/relations?t=latest&viewer=user&relation=left_of'   # what is on the user's left\n"
            << "  curl '" << url << "/v1/render?t=latest&viewer=user' -o user.png   # the table through the user's eyes\n"
            << "  curl '" << url << "/v1/events?type=started_moving'\n"
            << "  curl -X POST " << url
            << "/v1/simulate -d '{\"horizon\":2,\"changes\":[{\"action\":\"push\",\"object\":\"o1\",\"velocity\":[0.3,0,0]}]}'\n";
  std::cout << "or in English (the same binary's say and chat):\n"
            << "  simrip say --server " << url << " \"what is on my left\"\n";
  if (robot) {
    std::cout << "  curl -X POST " << url << "/v1/commands -d '{\"action\":\"weigh\",\"object\":\"o1\"}'\n"
              << "  simrip say --server " << url << " \"touch the blue block\"\n"
              << "  simrip chat --server " << url << "\n";
  }
  std::cout << std::flush;
}

//! Tells the query service whether the recording still runs, whichever of the two threads
//! gets there first: the recording may end (--seconds) before the service exists.
class RecordingFlag {
 public:
  void Report(EpisodeQueries& queries) {
    std::lock_guard lock(mutex_);
    queries_ = &queries;
    queries.SetRecording(!ended_);
  }
  void Ended() {
    std::lock_guard lock(mutex_);
    ended_ = true;
    if (queries_ != nullptr) queries_->SetRecording(false);
  }

 private:
  std::mutex mutex_;
  EpisodeQueries* queries_ = nullptr;
  bool ended_ = false;
};

int Demo(const DemoArgs& args) {
  InstallStopSignal();
  auto plan = args.scene.empty() ? PlanFor(args.scenario, args.seed, args.seconds, true)
                                 : PlanForScene(args.scene, args.seed, args.seconds, true);
  if (!plan) {
    std::cerr << "simrip demo: " << plan.error() << "\n";
    return kExitUsage;
  }
  plan->real_time = true;
  plan->pace = args.pace;
  plan->lock_step = args.lock_step;
  plan->options.commit_period = 10;  // answers lag the live world by at most 0.1 s
  const std::filesystem::path db =
      args.db.empty() ? std::filesystem::temp_directory_path() / ("simrip-demo-" + std::to_string(::getpid()) + ".db")
                      : std::filesystem::path(args.db);

  // A tabletop's robot takes clients' commands; it outlives both the recording and the server.
  RobotCommands robot(args.lock_step);
  const bool tabletop = plan->scene || FindScenario(args.scenario)->tabletop;
  if (args.lock_step && !tabletop) {
    std::cerr << "simrip demo: --lock-step needs a tabletop: " << args.scenario << " has no robot to command\n";
    return kExitUsage;
  }
  if (tabletop) plan->commands = &robot;

  std::promise<void> first_commit;
  auto ready = first_commit.get_future();
  std::optional<StoreError> failure;
  RecordingFlag flag;
  std::thread recording([&] {
    bool announced = false;
    const auto done = RecordScenario(*plan, db, StopRequested(), [&](Tick) {
      if (!std::exchange(announced, true)) first_commit.set_value();
    });
    if (!done) failure = done.error();
    flag.Ended();
    if (!announced) first_commit.set_value();
  });
  ready.wait();
  if (failure) {
    recording.join();
    std::cerr << "simrip demo: " << failure->message << "\n";
    return kExitFailure;
  }
  auto live = LiveServer::Open(db);
  if (!live) {
    RequestStop();
    recording.join();
    std::cerr << "simrip demo: " << live.error() << "\n";
    return kExitFailure;
  }
  flag.Report(*live->queries);
  HttpServerConfig config;
  if (tabletop) config.handler.commands = &robot;
  if (auto served = live->Serve("127.0.0.1", args.port, config); !served) {
    RequestStop();
    recording.join();  // before `live` goes: the recording thread tells its queries it ended
    std::cerr << "simrip demo: " << served.error() << "\n";
    return kExitFailure;
  }
  PrintTour(live->url, db.string(), tabletop);
  WaitForStop();
  recording.join();
  live->server->Stop();
  if (failure) {
    std::cerr << "simrip demo: recording stopped: " << failure->message << "\n";
    return kExitFailure;
  }
  std::cout << "stopped; the episode is in " << db.string() << "\n";
  return kExitOk;
}

}  // namespace

void AddDemoCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand("demo", "Record a scripted tabletop live while serving queries over it");
  auto args = std::make_shared<DemoArgs>();
  command->add_option("--port", args->port, "TCP port; 0 picks a free one")->capture_default_str();
  command->add_option("--db", args->db, "the new episode file; default: a fresh file in the temporary directory");
  CLI::Option* scenario =
      command->add_option("--scenario", args->scenario, "built-in scenario (see `simrip scenarios`)")->capture_default_str();
  command->add_option("--scene", args->scene, "a tabletop of your own instead: a scene file (docs/SCENES.md)")
      ->excludes(scenario);
  command->add_option("--seed", args->seed, "scenario seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  command->add_option("--seconds", args->seconds, "stop recording after this long (keeps serving); default: never");
  CLI::Option* pace =
      command
          ->add_option("--pace", args->pace,
                       "episode seconds per wall-clock second: 4 runs the tabletop four times faster than real time")
          ->check(CLI::Range(0.1, 50.0))
          ->capture_default_str();
  command
      ->add_flag("--lock-step", args->lock_step,
                 "time passes only while the scene's script plays or a command runs (wait lets it pass), "
                 "never with the wall clock: the same commands give the same episode")
      ->excludes(pace);
  command->callback([&run, args] { run = [args] { return Demo(*args); }; });
}

}  // namespace simrip
