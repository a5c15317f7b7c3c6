// SimRip tests — the soak's summary: measures summed over runs, ghosts split from those a
// pushed-off token leaves before the robot could have noticed, and notices judged in time.
#include <gtest/gtest.h>

#include "soak/soak_report.hpp"

namespace simrip {
namespace {

CommandRecord Command(int ghosts, int awaiting_look, bool right) {
  CommandRecord record;
  record.body = R"({"action":"touch","object":"o1"})";
  record.on_table = 4;
  record.matched = 4 - ghosts;
  record.ghosts = ghosts;
  record.awaiting_look = awaiting_look;
  record.right = right;
  return record;
}

PushedOff Off(std::int64_t look_tick, std::int64_t gone_tick) {
  PushedOff off;
  off.object = 2;
  off.model_id = "o3";
  off.look_tick = look_tick;
  off.gone_tick = gone_tick;
  return off;
}

TEST(SoakReportTest, GhostsAwaitingALookAreCountedApartAndNoticesWithinTwoSecondsOfTheLook) {
  SoakRun first, second;
  first.seed = 1;
  first.commands = {Command(1, 1, true), Command(1, 0, false)};
  first.pushed_off = {Off(500, 650)};   // judged gone 1.5 s after the look: in time
  second.seed = 2;
  second.commands = {Command(2, 1, true)};
  second.pushed_off = {Off(500, 750), Off(-1, -1)};  // 2.5 s after the look; never looked there

  const SoakSummary summary = Summarize({first, second});
  EXPECT_EQ(summary.commands, 3);
  EXPECT_EQ(summary.ghosts, 4);
  EXPECT_EQ(summary.awaiting_look, 2);
  EXPECT_EQ(summary.right, 2);
  EXPECT_EQ(summary.pushed_off, 3);
  EXPECT_EQ(summary.noticed, 1);

  const std::string text = FormatSummary(summary);
  EXPECT_NE(text.find("| model objects matching no true object (summed over command ends) | 4 |"), std::string::npos) << text;
  EXPECT_NE(text.find("judged below | 2 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| 1 of 3 |"), std::string::npos) << text;
  EXPECT_NE(text.find("seed 1 #2 " + first.commands[1].body), std::string::npos) << "the wrong command is listed: " << text;
  EXPECT_NE(text.find("(late or never)"), std::string::npos) << text;
}

TEST(SoakReportTest, CommandsThatStruckTheUserAreCountedApartFromOnesTheUserRanInto) {
  SoakRun run;
  run.commands = {Command(0, 0, true), Command(0, 0, false), Command(0, 0, true), Command(0, 0, false)};
  run.commands[1].user_touch_ticks = 3;
  run.commands[1].user_struck_ticks = 2;
  run.commands[2].user_touch_ticks = 14;  // the hand ran into the robot
  run.commands[3].user_touch_ticks = run.commands[3].user_struck_ticks = 5;
  const SoakSummary summary = Summarize({run});
  EXPECT_EQ(summary.struck_user, 2);
  EXPECT_EQ(summary.user_struck_ticks, 7);
  EXPECT_EQ(summary.touched_by_user, 1);
  EXPECT_EQ(summary.user_touch_ticks, 22);
  const std::string text = FormatSummary(summary);
  EXPECT_NE(text.find("moved into the user's hand (ticks) | 2 (7) |"), std::string::npos) << text;
  EXPECT_NE(text.find("ran into the robot (ticks of contact in all) | 1 (22) |"), std::string::npos) << text;
}

TEST(SoakReportTest, PlacementsAreCountedSetDownKeptAndRefusedWithTheirError) {
  SoakRun run;
  run.seed = 3;
  for (const auto& [kept, error] : {std::pair{true, 0.002}, std::pair{true, 0.004}, std::pair{false, 0.02}}) {
    CommandRecord put = Command(0, 0, kept);
    put.placement = "left_of";
    put.set_down = true;
    put.placement_kept = kept;
    put.placement_error = error;
    run.commands.push_back(put);
  }
  CommandRecord refused = Command(0, 0, true);
  refused.placement = "between";
  refused.status = 409;
  refused.answer = "cannot_place";
  run.commands.push_back(refused);
  const SoakSummary summary = Summarize({run});
  EXPECT_EQ(summary.placed, 3);
  EXPECT_EQ(summary.placement_kept, 2);
  EXPECT_EQ(summary.placement_refused, 1);
  EXPECT_DOUBLE_EQ(summary.placement_median, 0.004);
  const std::string text = FormatSummary(summary);
  EXPECT_NE(text.find("where the placement says (docs/PLACEMENT.md) | 2 of 3 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| 4.0 / 20.0 mm |"), std::string::npos) << text;
  EXPECT_NE(text.find("(cannot_place; counted right) | 1 |"), std::string::npos) << text;
}

}  // namespace
}  // namespace simrip
