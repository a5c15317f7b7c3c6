// SimRip tests — `simrip say` and `simrip chat` as a person runs them against `simrip demo`
// (the "grounding" scene, seed 0): what they print, in English and as JSON, their exit
// statuses, and what the robot then did, in the server's events and in the plant's truth.
// Each suite has its own demo: a robot that acted leaves a table whose model differs from
// the scene's (objects re-identified after the arm moved), so acting suites start fresh.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/child_process.hpp"
#include "tests/cli/http_client.hpp"
#include "tests/clients/language/utterance_suite.hpp"

namespace simrip::language_testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using testing::ChildExit;

//! Bounds that only matter when something is broken: a reply that plans takes well under a
//! second, one that acts a few seconds at the demo's pace.
constexpr milliseconds kPlanTimeout{20000};
constexpr milliseconds kActTimeout{60000};

std::vector<std::string> Lines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

//! `simrip say ARGS...`.
ChildExit Say(std::vector<std::string> args, milliseconds timeout = kPlanTimeout) {
  args.insert(args.begin(), {SIMRIP_EXECUTABLE, "say"});
  return testing::Run(args, timeout);
}

//! `simrip chat ARGS...` reading `input` on stdin (ChildProcess gives stdin /dev/null, so a
//! shell pipes it in; the pipeline's status is simrip's).
ChildExit Chat(const std::string& input, std::vector<std::string> args, milliseconds timeout = kPlanTimeout) {
  std::vector<std::string> argv{"/bin/sh", "-c", R"(input=$1; shift; printf '%s' "$input" | "$@")", "chat-test", input,
                                SIMRIP_EXECUTABLE, "chat"};
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::Run(argv, timeout);
}

//! Each line of a --json run, parsed; a line that is not JSON fails the test.
std::vector<json> JsonLines(const ChildExit& run) {
  std::vector<json> replies;
  for (const std::string& line : Lines(run.out)) {
    json reply = json::parse(line, nullptr, false);
    EXPECT_TRUE(reply.is_object()) << "not a JSON object: " << line;
    replies.push_back(std::move(reply));
  }
  return replies;
}

//! The objects a reply's plan acts on, step by step.
std::vector<std::string> PlannedObjects(const json& reply) {
  std::vector<std::string> ids;
  for (const json& step : reply.value("plan", json::array())) {
    if (step.contains("command") && step["command"].contains("object")) ids.push_back(step["command"]["object"]);
  }
  return ids;
}

std::string Describe(const ChildExit& run) {
  return "exit " + std::to_string(run.code) + (run.timed_out ? " (timed out)" : "") + "\nstdout: " + run.out +
         "\nstderr: " + run.err;
}

//! A suite with a demo of its own, started once for all its tests, and reads of the server
//! beside the CLI's. `Suite` only makes each suite's demo a different one.
template <typename Suite>
class DemoSuite : public ::testing::Test {
 protected:
  using Scene = SceneUnderTest;
  static void SetUpTestSuite() { scene_ = new Scene({"--scenario", "grounding", "--seed", "0"}, kGroundingSettled); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  static const std::string& Url() { return scene_->demo.url(); }
  static inline Scene* scene_ = nullptr;

  static json Get(const std::string& target) {
    auto reply = testing::HttpGet(scene_->demo.port(), target);
    if (!reply || reply->status != 200) {
      ADD_FAILURE() << "GET " << target << ": " << (reply ? reply->body : reply.error());
      return json::object();
    }
    return json::parse(reply->body);
  }
  //! The objects the robot's touched events name, in order.
  static std::vector<std::string> Touched() {
    std::vector<std::string> ids;
    for (const json& e : Get("/v1/events?type=touched").value("events", json::array())) ids.push_back(e["object"]);
    return ids;
  }
  static std::vector<std::string> ObjectIds() {
    std::vector<std::string> ids;
    for (const json& o : Get("/v1/objects?t=latest").value("objects", json::array())) ids.push_back(o["id"]);
    return ids;
  }
};

// --- say: planning, refusals, bad usage; the robot never acts here.

class CliLanguageSay : public DemoSuite<CliLanguageSay> {};

TEST_F(CliLanguageSay, PlanOnlyPrintsOneEnglishLineNamingThePlan) {
  const ChildExit json_run = Say({"--plan-only", "--json", "--server", Url(), "touch the blue ball"});
  ASSERT_EQ(json_run.code, 0) << Describe(json_run);
  const std::string id = JsonLines(json_run).at(0)["plan"].at(0)["command"].value("object", "");

  const ChildExit run = Say({"--plan-only", "--server", Url(), "touch the blue ball"});
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << Describe(run);
  // The plan in words: what the robot would do, and to which object.
  EXPECT_TRUE(Contains(lines[0], "touch")) << lines[0];
  EXPECT_TRUE(Contains(lines[0], id) || Contains(lines[0], "blue ball")) << lines[0] << " (the plan touches " << id << ")";
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST_F(CliLanguageSay, PlanOnlyJsonIsOneObjectWithThePlanOnAnObjectTheServerHas) {
  const ChildExit run = Say({"--plan-only", "--json", "--server", Url(), "touch the blue ball"});
  ASSERT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 1u) << Describe(run);
  const json& reply = replies[0];
  EXPECT_EQ(reply.value("status", ""), "planned") << reply.dump();
  EXPECT_EQ(reply.value("utterance", ""), "touch the blue ball") << reply.dump();
  ASSERT_TRUE(reply.contains("parse") && reply["parse"].is_object()) << reply.dump();
  EXPECT_EQ(reply["parse"]["descriptions"].at(0).value("colour", ""), "blue") << reply.dump();
  ASSERT_TRUE(reply.contains("plan") && reply["plan"].is_array() && !reply["plan"].empty()) << reply.dump();

  const json& command = reply["plan"].back()["command"];
  EXPECT_EQ(command.value("action", ""), "touch") << reply.dump();
  const std::vector<std::string> ids = ObjectIds();
  EXPECT_NE(std::find(ids.begin(), ids.end(), command.value("object", "")), ids.end())
      << command.dump() << " names no object of /v1/objects";
  EXPECT_EQ(scene_->names.OfId(command["object"]), "blue ball") << command.dump();
  // Planning sends nothing: no touch, and no reply says something was done.
  EXPECT_FALSE(reply.contains("done")) << reply.dump();
  EXPECT_TRUE(Touched().empty());
}

TEST_F(CliLanguageSay, AnUnknownWordIsNamedAndExitsTwo) {
  const ChildExit run = Say({"--server", Url(), "frobnicate the ball"});
  EXPECT_EQ(run.code, 2) << Describe(run);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << Describe(run);
  EXPECT_TRUE(Contains(lines[0], "'frobnicate'")) << lines[0];

  const ChildExit json_run = Say({"--json", "--server", Url(), "frobnicate the ball"});
  EXPECT_EQ(json_run.code, 2) << Describe(json_run);
  const std::vector<json> replies = JsonLines(json_run);
  ASSERT_EQ(replies.size(), 1u) << Describe(json_run);
  EXPECT_EQ(replies[0].value("status", ""), "not_understood") << replies[0].dump();
  EXPECT_TRUE(Contains(replies[0].value("answer", ""), "frobnicate")) << replies[0].dump();
}

TEST_F(CliLanguageSay, AnEmptyUtteranceExitsTwo) {
  for (const std::string utterance : {"", "   "}) {
    SCOPED_TRACE("\"" + utterance + "\"");
    const ChildExit run = Say({"--server", Url(), utterance});
    EXPECT_EQ(run.code, 2) << Describe(run);
    const std::vector<std::string> lines = Lines(run.out);
    ASSERT_EQ(lines.size(), 1u) << Describe(run);
    EXPECT_TRUE(Contains(lines[0], "didn't hear anything")) << lines[0];
  }
}

TEST_F(CliLanguageSay, A100KilobyteUtteranceIsRefusedForItsLength) {
  // Words it knows, so only the length can be at fault; refused unread, so it ends at once.
  std::string utterance = "touch the blue ball";
  while (utterance.size() < 100000) utterance += " and the blue ball";
  const ChildExit run = Say({"--server", Url(), utterance});
  EXPECT_FALSE(run.timed_out);
  EXPECT_EQ(run.code, 2) << Describe(run).substr(0, 2000);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << run.out.substr(0, 2000);
  EXPECT_TRUE(Contains(lines[0], "too long")) << lines[0];
  EXPECT_LT(lines[0].size(), 200u) << "the refusal should not echo the utterance";
}

TEST_F(CliLanguageSay, ANoServerExitsOneNamingTheServer) {
  // Port 1 is privileged and nothing in the tests listens there: the connection is refused.
  const ChildExit run = Say({"--server", "http://127.0.0.1:1", "touch the blue ball"});
  EXPECT_EQ(run.code, 1) << Describe(run);
  EXPECT_TRUE(Contains(run.out + run.err, "http://127.0.0.1:1")) << Describe(run);
}

TEST_F(CliLanguageSay, ABadServerUrlExitsTwoNamingTheOption) {
  for (const std::string& server : std::vector<std::string>{"ftp://x", Url() + "/v1/health"}) {
    SCOPED_TRACE(server);
    const ChildExit run = Say({"--server", server, "touch the blue ball"});
    EXPECT_EQ(run.code, 2) << Describe(run);
    EXPECT_TRUE(Contains(run.err, "--server")) << Describe(run);
    EXPECT_TRUE(Contains(run.err, server)) << Describe(run);
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

TEST_F(CliLanguageSay, AMissingUtteranceIsBadUsage) {
  const ChildExit run = Say({"--server", Url()});
  EXPECT_EQ(run.code, 2) << Describe(run);
  EXPECT_TRUE(Contains(run.err, "utterance")) << Describe(run);
}

TEST_F(CliLanguageSay, AnAmbiguousDescriptionAsksWhichAndDoesNothing) {
  // The scene has three look-alike blue blocks: "the blue block" fits each equally.
  const ChildExit run = Say({"--server", Url(), "touch the blue block"});
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u) << Describe(run);
  EXPECT_EQ(lines[0].rfind("Which blue block", 0), 0u) << lines[0];

  const ChildExit json_run = Say({"--json", "--server", Url(), "touch the blue block"});
  EXPECT_EQ(json_run.code, 0) << Describe(json_run);
  const json reply = JsonLines(json_run).at(0);
  EXPECT_EQ(reply.value("status", ""), "clarify") << reply.dump();
  std::vector<std::string> candidates;
  for (const json& c : reply.value("candidates", json::array())) candidates.push_back(scene_->names.OfId(c["id"]));
  std::sort(candidates.begin(), candidates.end());
  EXPECT_EQ(candidates, (std::vector<std::string>{"heavy blue", "light blue", "other heavy blue"})) << reply.dump();
  for (const json& c : reply.value("candidates", json::array())) {
    EXPECT_TRUE(Contains(lines[0], c["id"].get<std::string>())) << lines[0] << " does not offer " << c["id"];
  }
  EXPECT_FALSE(reply.contains("plan")) << reply.dump();
  EXPECT_TRUE(Touched().empty()) << "the robot acted on an ambiguous request";
}

// --- chat, planning only: what carries from one line to the next, and how it ends.

class CliLanguageChat : public DemoSuite<CliLanguageChat> {
 protected:
  static ChildExit PlanningChat(const std::string& input) {
    return Chat(input, {"--plan-only", "--json", "--server", Url()});
  }
};

TEST_F(CliLanguageChat, ItIsWhatTheLastLineWasAbout) {
  const ChildExit run = PlanningChat("touch the blue ball\ntouch it\n");
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 2u) << Describe(run);
  for (const json& reply : replies) ASSERT_EQ(reply.value("status", ""), "planned") << reply.dump();
  const json first = replies[0]["plan"].back()["command"], second = replies[1]["plan"].back()["command"];
  EXPECT_EQ(scene_->names.OfId(first["object"]), "blue ball") << first.dump();
  EXPECT_EQ(second.value("action", ""), "touch") << second.dump();
  EXPECT_EQ(second["object"], first["object"]) << "\"it\" was the blue ball";
}

TEST_F(CliLanguageChat, ADescriptionOnTheNextLineAnswersTheQuestion) {
  // Both the heavy and the light blue block were on the user's left before the seat change;
  // from the user's new seat the light one is on the left of the two, as the question offers.
  // (Not "closest to you": the robot's head, which that measures from, swings with every look.)
  const ChildExit run = PlanningChat("touch the blue block that was on my left\nthe one on my left\n");
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 2u) << Describe(run);
  ASSERT_EQ(replies[0].value("status", ""), "clarify") << replies[0].dump();
  std::vector<std::string> asked;
  for (const json& c : replies[0]["candidates"]) asked.push_back(scene_->names.OfId(c["id"]));
  std::sort(asked.begin(), asked.end());
  EXPECT_EQ(asked, (std::vector<std::string>{"heavy blue", "light blue"})) << replies[0].dump();
  ASSERT_EQ(replies[1].value("status", ""), "planned") << replies[1].dump();
  // The answer completes the first utterance, not a new one.
  EXPECT_EQ(replies[1].value("utterance", ""), "touch the blue block that was on my left") << replies[1].dump();
  EXPECT_EQ(scene_->names.Of(replies[1]["plan"]), (std::vector<std::string>{"light blue"})) << replies[1].dump();
}

TEST_F(CliLanguageChat, AnUnclearAnswerLeavesTheQuestionStanding) {
  // Both candidates are blue blocks, so "the blue one" tells them no further apart; an id,
  // in any case, then settles it.
  const ChildExit asked = PlanningChat("touch the blue block that was on my left\n");
  const json question = JsonLines(asked).at(0);
  ASSERT_EQ(question.value("status", ""), "clarify") << question.dump();
  const std::string id = question["candidates"].at(0)["id"];
  std::string shouted = id;
  std::transform(shouted.begin(), shouted.end(), shouted.begin(), [](unsigned char c) { return std::toupper(c); });

  const ChildExit run = PlanningChat("touch the blue block that was on my left\nthe blue one\n" + shouted + "\n");
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 3u) << Describe(run);
  EXPECT_EQ(replies[1].value("status", ""), "clarify") << replies[1].dump();
  EXPECT_FALSE(replies[1].contains("plan")) << replies[1].dump();
  ASSERT_EQ(replies[2].value("status", ""), "planned") << replies[2].dump();
  EXPECT_EQ(replies[2]["plan"].back()["command"].value("object", ""), id) << replies[2].dump();
}

//! An option of the robot's question ("the one on your left (o4)") as the user says it back:
//! without the id, and with the robot's "you" and "your" turned into the user's "me" and "my".
std::string InTheUsersWords(const std::string& option) {
  std::istringstream words(option.substr(0, option.rfind(" (")));
  std::string said;
  for (std::string word; words >> word;) {
    if (word == "your") word = "my";
    else if (word == "my") word = "your";
    else if (word == "you") word = "me";
    else if (word == "me") word = "you";
    said += (said.empty() ? "" : " ") + word;
  }
  return said;
}

TEST_F(CliLanguageChat, EachOptionOfTheQuestionSaidBackPicksItsObject) {
  const std::string utterance = "touch the blue block that was on my left";
  const json question = JsonLines(PlanningChat(utterance + "\n")).at(0);
  ASSERT_EQ(question.value("status", ""), "clarify") << question.dump();
  ASSERT_EQ(question["options"].size(), question["candidates"].size()) << question.dump();
  for (std::size_t i = 0; i < question["options"].size(); ++i) {
    const std::string answer = InTheUsersWords(question["options"][i]);
    const std::string id = question["candidates"][i]["id"];
    SCOPED_TRACE(question.value("answer", "") + " — \"" + answer + "\" should be " + id);
    const std::vector<json> replies = JsonLines(PlanningChat(utterance + "\n" + answer + "\n"));
    ASSERT_EQ(replies.size(), 2u);
    EXPECT_EQ(replies[1].value("status", ""), "planned") << replies[1].dump();
    EXPECT_EQ(PlannedObjects(replies[1]), (std::vector<std::string>{id})) << replies[1].dump();
  }
}

TEST_F(CliLanguageChat, AnEmptyLineEndsTheChat) {
  const ChildExit run = PlanningChat("touch the blue ball\n\ntouch the green ball\n");
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 1u) << "a line after the empty one was answered: " << Describe(run);
  EXPECT_EQ(replies[0].value("utterance", ""), "touch the blue ball");
}

TEST_F(CliLanguageChat, EndOfInputEndsTheChat) {
  const ChildExit nothing = PlanningChat("");
  EXPECT_EQ(nothing.code, 0) << Describe(nothing);
  EXPECT_TRUE(nothing.out.empty()) << nothing.out;

  // The last line needs no newline.
  const ChildExit unterminated = PlanningChat("touch the blue ball");
  EXPECT_EQ(unterminated.code, 0) << Describe(unterminated);
  const std::vector<json> replies = JsonLines(unterminated);
  ASSERT_EQ(replies.size(), 1u) << Describe(unterminated);
  EXPECT_EQ(replies[0].value("status", ""), "planned") << replies[0].dump();
}

TEST_F(CliLanguageChat, ALineNotUnderstoodIsAnsweredAndTheChatGoesOn) {
  const ChildExit run = Chat("frobnicate the ball\ntouch the blue ball\n", {"--plan-only", "--server", Url()});
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 2u) << Describe(run);
  EXPECT_TRUE(Contains(lines[0], "'frobnicate'")) << lines[0];
  EXPECT_FALSE(Contains(lines[1], "frobnicate")) << lines[1];
}

// --- chat, acting: the clarified object is the one touched, and "it" is it again.

class CliLanguageChatActs : public DemoSuite<CliLanguageChatActs> {};

TEST_F(CliLanguageChatActs, TheAnsweredQuestionIsTouchedAndItIsTouchedAgain) {
  const std::string url = Url();
  const std::string utterance = "touch the blue block that was on my left";
  // The question, first without acting, to know which ids it offers.
  const ChildExit asked = Say({"--plan-only", "--json", "--server", url, utterance});
  const json question = JsonLines(asked).at(0);
  ASSERT_EQ(question.value("status", ""), "clarify") << question.dump();
  ASSERT_EQ(question["candidates"].size(), 2u) << question.dump();
  // The one listed last, so the answer is not merely the robot's first guess.
  const std::string chosen = question["candidates"].back()["id"];
  const std::string name = scene_->names.OfId(chosen);
  ASSERT_TRUE(name == "heavy blue" || name == "light blue") << question.dump();

  // The empty line ends the chat: the green ball after it must not be touched.
  const ChildExit run = Chat(utterance + "\n" + chosen + "\ntouch it\n\ntouch the green ball\n", {"--json", "--server", url},
                             kActTimeout);
  EXPECT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 3u) << Describe(run);
  EXPECT_EQ(replies[0].value("status", ""), "clarify") << replies[0].dump();
  EXPECT_TRUE(Contains(replies[0].value("answer", ""), chosen)) << replies[0].dump();

  std::vector<std::pair<std::int64_t, std::int64_t>> touches;  // ticks of each touch
  for (std::size_t i = 1; i < replies.size(); ++i) {
    const json& reply = replies[i];
    ASSERT_EQ(reply.value("status", ""), "done") << reply.dump();
    std::vector<std::string> touched;
    for (const json& step : reply["done"]) {
      if (step["command"]["action"] != "touch") continue;
      touched.push_back(step["command"]["object"]);
      touches.emplace_back(std::llround(step["outcome"]["t_start"].get<double>() * 100),
                           std::llround(step["outcome"]["t_end"].get<double>() * 100));
    }
    EXPECT_EQ(touched, (std::vector<std::string>{chosen})) << reply.dump();
  }
  // The robot's memory of what it did, and the plant's truth of where its hand was.
  EXPECT_EQ(Touched(), (std::vector<std::string>{chosen, chosen}));
  for (const auto& [from, to] : touches) {
    scene_->demo.WaitForTruth(to);
    const std::set<std::string> contacts = scene_->demo.RobotTouched(from, to);
    EXPECT_EQ(contacts, (std::set<std::string>{name})) << "ticks " << from << "-" << to;
  }
}

// --- say, acting: a weighing, checked against the plant's true mass.

class CliLanguageWeigh : public DemoSuite<CliLanguageWeigh> {};

TEST_F(CliLanguageWeigh, TheGreenBallsWeightIsItsTrueMass) {
  const ChildExit run = Say({"--json", "--server", Url(), "weigh the green ball"}, kActTimeout);
  ASSERT_EQ(run.code, 0) << Describe(run);
  const std::vector<json> replies = JsonLines(run);
  ASSERT_EQ(replies.size(), 1u) << Describe(run);
  const json& reply = replies[0];
  EXPECT_EQ(reply.value("status", ""), "done") << reply.dump();
  json weighing;
  for (const json& step : reply.value("done", json::array())) {
    if (step["command"]["action"] == "weigh") weighing = step;
  }
  ASSERT_TRUE(weighing.is_object()) << "no weighing in " << reply.dump();
  EXPECT_EQ(scene_->names.OfId(weighing["command"]["object"]), "green ball") << weighing.dump();
  ASSERT_TRUE(weighing["outcome"].contains("weight")) << weighing.dump();
  const double weight = weighing["outcome"]["weight"]["value"].get<double>();
  // The weighing procedure's own accuracy bound (tests/tabletop/robot_commands_test.cpp).
  const double mass = scene_->demo.TrueMass("green ball");
  EXPECT_NEAR(weight, mass, 0.15 * mass) << weighing.dump();
  EXPECT_TRUE(Contains(reply.value("answer", ""), "kg")) << reply.dump();
  // The model remembers the reading.
  const json object = Get("/v1/objects/" + weighing["command"]["object"].get<std::string>() + "?t=latest");
  EXPECT_DOUBLE_EQ(object["weight"].value("value", 0.0), weight) << object.dump();
}

}  // namespace
}  // namespace simrip::language_testing
