// SimRip tests — the headline, end to end over 20 seeded layouts of the "grounding" scene:
// "touch the heavy blue block that was on my left". Two look-alike blue blocks of different
// mass were on the user's left before they changed seats; a third, heavy, is on their left
// only now. The client must weigh exactly the two, touch the heavy one, and the plant's truth
// must show the robot's hand on that block.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "clients/language/api_client.hpp"
#include "clients/language/conversation.hpp"
#include "tests/clients/language/tabletop_demo.hpp"
#include "tests/clients/language/truth_names.hpp"

namespace simrip::language_testing {
namespace {

using language::ApiClient;
using language::Conversation;
using language::Reply;
using nlohmann::json;

class Headline : public ::testing::TestWithParam<int> {};

TEST_P(Headline, WeighsTheTwoThatWereOnTheLeftAndTouchesTheHeavyOne) {
  TabletopDemo demo({"--scenario", "grounding", "--seed", std::to_string(GetParam())}, kGroundingSettled);
  ApiClient api(demo.url());
  TruthNames names(demo, api);

  // The present tense would pick the other heavy blue block: the contrast the past must make.
  Conversation planner(api, /*act=*/false);
  const Reply now = planner.Say("touch the heavy blue block that is on my left");
  ASSERT_EQ(now.status, Reply::Status::kPlanned) << now.english;
  EXPECT_EQ(names.Of(now.json["plan"]), (std::vector<std::string>{"other heavy blue"})) << now.json.dump();

  Conversation conversation(api);
  const Reply reply = conversation.Say("touch the heavy blue block that was on my left");
  ASSERT_EQ(reply.status, Reply::Status::kDone) << reply.english << "\n" << reply.json.dump();

  std::vector<std::string> weighed, touched;
  std::int64_t touch_from = 0, touch_to = 0;
  for (const json& step : reply.json["done"]) {
    const std::string action = step["command"]["action"];
    const std::string name = names.OfId(step["command"]["object"]);
    if (action == "weigh") weighed.push_back(name);
    if (action == "touch") {
      touched.push_back(name);
      touch_from = std::llround(step["outcome"]["t_start"].get<double>() * 100);
      touch_to = std::llround(step["outcome"]["t_end"].get<double>() * 100);
    }
  }
  std::sort(weighed.begin(), weighed.end());
  EXPECT_EQ(weighed, (std::vector<std::string>{"heavy blue", "light blue"})) << reply.json["done"].dump();
  EXPECT_EQ(touched, (std::vector<std::string>{"heavy blue"}));

  // The plant's truth: the robot's hand was on the heavy blue block, on no other, while touching.
  demo.WaitForTruth(touch_to);
  const std::set<std::string> contacts = demo.RobotTouched(touch_from, touch_to);
  EXPECT_TRUE(contacts.contains("heavy blue")) << "the robot touched: " << ::testing::PrintToString(contacts);
  EXPECT_EQ(contacts.size(), 1u) << "the robot touched: " << ::testing::PrintToString(contacts);
}

INSTANTIATE_TEST_SUITE_P(TwentyLayouts, Headline, ::testing::Range(0, 20));

}  // namespace
}  // namespace simrip::language_testing
