// SimRip — `simrip serve`: answers queries over recorded episodes, opened read-only: one file,
// several, or folders of them, each opened only when a query first asks for it.
#include <iostream>
#include <vector>

#include "query/episode_library.hpp"
#include "app/cli_commands.hpp"
#include "app/cli_options.hpp"
#include "server/http_server.hpp"
#include "app/stop_signal.hpp"

namespace simrip {
namespace {

struct ServeArgs {
  std::vector<std::string> db;     //!< --db, repeatable
  std::vector<std::string> paths;  //!< positional: episode files and folders
  std::uint16_t port = 8080;
  std::string bind = "127.0.0.1";
  int threads = 2;
  std::size_t max_open = LibraryOptions{}.max_open;
};

int Serve(const ServeArgs& args) {
  std::vector<std::filesystem::path> paths(args.db.begin(), args.db.end());
  paths.insert(paths.end(), args.paths.begin(), args.paths.end());
  if (paths.empty()) {
    std::cerr << "simrip serve: give an episode file (--db FILE) or files and folders of them\n";
    return kExitUsage;
  }
  InstallStopSignal();
  auto library = EpisodeLibrary::Open(paths, LibraryOptions{.max_open = args.max_open});
  if (!library) {
    std::cerr << "simrip serve: " << library.error() << "\n";
    return kExitFailure;
  }
  for (const std::string& note : (*library)->notes()) std::cerr << "simrip serve: " << note << "\n";
  HttpServer server(**library, HttpServerConfig{.threads = args.threads});
  const auto port = server.Start(args.bind, args.port);
  if (!port) {
    std::cerr << "simrip serve: " << port.error() << "\n";
    return kExitFailure;
  }
  std::cout << "listening on " << ServerUrl(args.bind, *port) << "\n"
            << "serving " << (*library)->size() << ((*library)->size() == 1 ? " episode" : " episodes")
            << " (list them at /v1/episodes)" << std::endl;
  WaitForStop();
  server.Stop();
  return kExitOk;
}

}  // namespace

void AddServeCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand(
      "serve", "Answer queries over recorded episodes, opened read-only: files, or folders of them");
  auto args = std::make_shared<ServeArgs>();
  command->add_option("--db", args->db, "an episode file; may be given more than once");
  command->add_option("paths", args->paths, "more episode files, or folders of them");
  command->add_option("--port", args->port, "TCP port; 0 picks a free one")->capture_default_str();
  command->add_option("--bind", args->bind, "address to listen on")->capture_default_str();
  command->add_option("--threads", args->threads, "server threads")->check(CLI::Range(1, 64))->capture_default_str();
  command->add_option("--max-open", args->max_open, "episodes kept open for queries at once")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  command->callback([&run, args] { run = [args] { return Serve(*args); }; });
}

}  // namespace simrip
