// SimRip — `simrip serve`: answers queries over a recorded episode, opened read-only.
#include <iostream>

#include "query/episode_queries.hpp"
#include "server/cli_commands.hpp"
#include "server/cli_options.hpp"
#include "server/http_server.hpp"
#include "server/stop_signal.hpp"

namespace simrip {
namespace {

struct ServeArgs {
  std::string db;
  std::uint16_t port = 8080;
  std::string bind = "127.0.0.1";
  int threads = 2;
};

int Serve(const ServeArgs& args) {
  InstallStopSignal();
  auto queries = EpisodeQueries::Open(args.db);
  if (!queries) {
    std::cerr << "simrip serve: " << queries.error().message << "\n";
    return kExitFailure;
  }
  HttpServer server(**queries, HttpServerConfig{.threads = args.threads});
  const auto port = server.Start(args.bind, args.port);
  if (!port) {
    std::cerr << "simrip serve: " << port.error() << "\n";
    return kExitFailure;
  }
  std::cout << "listening on " << ServerUrl(args.bind, *port) << std::endl;
  WaitForStop();
  server.Stop();
  return kExitOk;
}

}  // namespace

void AddServeCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand("serve", "Answer queries over a recorded episode, opened read-only");
  auto args = std::make_shared<ServeArgs>();
  command->add_option("--db", args->db, "the episode file")->required();
  command->add_option("--port", args->port, "TCP port; 0 picks a free one")->capture_default_str();
  command->add_option("--bind", args->bind, "address to listen on")->capture_default_str();
  command->add_option("--threads", args->threads, "server threads")->check(CLI::Range(1, 64))->capture_default_str();
  command->callback([&run, args] { run = [args] { return Serve(*args); }; });
}

}  // namespace simrip
