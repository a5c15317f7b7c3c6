// SimRip — `simrip analyze`: a file of queries answered over many episode files in parallel,
// each answer the one the HTTP API gives, written as JSON lines or CSV.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "analysis/answer_writer.hpp"
#include "analysis/batch.hpp"
#include "analysis/episode_files.hpp"
#include "analysis/progress.hpp"
#include "analysis/query_file.hpp"
#include "app/cli_commands.hpp"

namespace simrip {
namespace {

struct AnalyzeArgs {
  std::string queries;
  std::string out;  //!< empty: stdout
  std::string format{kJsonlFormat};
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> paths;
};

int Analyze(const AnalyzeArgs& args) {
  const auto queries = LoadQueries(args.queries);
  if (!queries) {
    for (const std::string& error : queries.error()) std::cerr << "simrip analyze: " << error << "\n";
    return kExitUsage;
  }
  std::ofstream file;
  if (!args.out.empty()) {
    file.open(args.out, std::ios::binary | std::ios::trunc);
    if (!file) {
      std::cerr << "simrip analyze: cannot write " << args.out << "\n";
      return kExitFailure;
    }
  }
  std::ostream& out = args.out.empty() ? std::cout : file;
  const std::vector<std::filesystem::path> paths(args.paths.begin(), args.paths.end());
  const EpisodeFileList list = ListEpisodeFiles(paths);

  Progress progress(std::cerr, ::isatty(STDERR_FILENO) == 1, list.files.size());
  for (const std::string& note : list.notes) progress.Note(note);
  for (const std::string& failure : list.failures) progress.Note(failure);
  const std::unique_ptr<AnswerWriter> writer = MakeAnswerWriter(args.format, out, *queries);
  writer->Begin();
  const BatchTally tally = RunBatch(list.files, *queries, args.jobs,
                                    [&](const EpisodeAnswers& answers) { writer->Write(answers); }, progress);
  out.flush();
  if (!out) {
    std::cerr << "simrip analyze: writing the answers failed\n";
    return kExitFailure;
  }
  return tally.failed == 0 && list.failures.empty() ? kExitOk : kExitFailure;
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app, CommandRun& run) {
  CLI::App* command = app.add_subcommand(
      "analyze", "Answer a file of queries over episode files, or folders of them, in parallel; "
                 "each answer is the HTTP API's (docs/ANALYSIS.md)");
  auto args = std::make_shared<AnalyzeArgs>();
  command->add_option("--queries", args->queries,
                      "JSON lines, one query each: {\"query\":\"object\",\"object\":\"o1\",\"t\":2.5}, "
                      "kinds object, world, track, relations, events, simulate")
      ->required();
  command->add_option("--out", args->out, "write the answers here instead of stdout");
  command->add_option("--format", args->format, "jsonl: a JSON line per episode and query; csv: dotted columns")
      ->check(CLI::IsMember({std::string(kJsonlFormat), std::string(kCsvFormat)}))
      ->capture_default_str();
  command->add_option("--jobs", args->jobs, "worker threads, each answering whole episodes (default: one per core)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command->add_option("paths", args->paths, "episode files, or folders of them (not recursing)")->required();
  command->callback([&run, args] { run = [args] { return Analyze(*args); }; });
}

}  // namespace simrip
