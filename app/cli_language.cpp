// SimRip — `simrip say "..."` and `simrip chat`: the language-grounding client against a
// running server (`--server URL`), speaking only the HTTP API.
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include "clients/language/api_client.hpp"
#include "clients/language/conversation.hpp"
#include "app/cli_commands.hpp"

namespace simrip {
namespace {

struct LanguageArgs {
  std::string server = "http://127.0.0.1:8080";
  std::string utterance;
  bool json = false;
  bool plan_only = false;
};

//! A reply's exit status: the robot understood (whatever it then did or refused) is success.
int ExitFor(language::Reply::Status status) {
  switch (status) {
    case language::Reply::Status::kNotUnderstood: return kExitUsage;
    case language::Reply::Status::kFailed: return kExitFailure;
    default: return kExitOk;
  }
}

void Print(const language::Reply& reply, bool json) {
  if (json) std::cout << reply.json.dump() << "\n";
  else std::cout << reply.english << "\n";
  std::cout << std::flush;
}

std::unique_ptr<language::ApiClient> Connect(const LanguageArgs& args) {
  try {
    return std::make_unique<language::ApiClient>(args.server);
  } catch (const std::invalid_argument& e) {
    std::cerr << "simrip: --server: " << e.what() << "\n";
    return nullptr;
  }
}

int Say(const LanguageArgs& args) {
  auto api = Connect(args);
  if (!api) return kExitUsage;
  language::Conversation conversation(*api, !args.plan_only);
  const language::Reply reply = conversation.Say(args.utterance);
  Print(reply, args.json);
  return ExitFor(reply.status);
}

int Chat(const LanguageArgs& args) {
  auto api = Connect(args);
  if (!api) return kExitUsage;
  language::Conversation conversation(*api, !args.plan_only);
  const bool terminal = ::isatty(STDIN_FILENO) == 1;
  if (terminal) std::cout << "talking to " << api->server() << "; an empty line or Ctrl-D ends\n";
  std::string line;
  int status = kExitOk;
  while (true) {
    if (terminal) std::cout << "you> " << std::flush;
    if (!std::getline(std::cin, line) || line.empty() || line == "quit" || line == "bye") break;
    const language::Reply reply = conversation.Say(line);
    if (terminal && !args.json) std::cout << "robot> ";
    Print(reply, args.json);
    if (reply.status == language::Reply::Status::kFailed) status = kExitFailure;
  }
  return status;
}

void AddCommon(CLI::App& command, LanguageArgs& args) {
  command.add_option("--server", args.server, "the server's URL")->capture_default_str();
  command.add_flag("--json", args.json, "print the whole answer as JSON (referents, plan, what was done)");
  command.add_flag("--plan-only", args.plan_only, "plan without acting: no command is sent, not even a weighing");
}

}  // namespace

void AddLanguageCommands(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<LanguageArgs>();
  CLI::App* say = app.add_subcommand("say", "Tell the robot something or ask it a question, in English");
  say->add_option("utterance", args->utterance, "e.g. \"touch the heavy blue block that was on my left\"")->required();
  AddCommon(*say, *args);
  say->callback([&run, args] { run = [args] { return Say(*args); }; });

  CLI::App* chat = app.add_subcommand("chat", "Talk with the robot: one utterance per line, answers as they come");
  AddCommon(*chat, *args);
  chat->callback([&run, args] { run = [args] { return Chat(*args); }; });
}

}  // namespace simrip
