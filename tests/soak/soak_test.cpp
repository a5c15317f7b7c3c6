// SimRip — the small soak: three seeded random tabletops, twenty random commands each over
// /v1/commands in lock-step, every one measured against the truth with the evaluation library.
// It holds the model to what it achieves today (nothing on the table judged gone, the belief
// within 2 cm of the truth for everything in view, the held object within 2 cm, a token the
// user pushed off the table judged gone within 2 s of the robot's look there, a put relative to
// other objects leaving its object where the placement says), every answer
// well formed, and the whole soak episode replayed from its command log tick for tick; the
// measures it does not reach yet (docs/BENCHMARKS.md) are printed, not asserted.
#include <gtest/gtest.h>

#include "soak/soak_report.hpp"
#include "tabletop/episode_replay.hpp"
#include "tests/tabletop/lock_step_recording.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

constexpr int kCommands = 20;

class SoakTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SoakTest, TwentyRandomCommandsKeepTheModelTrueAndTheEpisodeReplays) {
  testing::TempFolder folder("soak");
  const SoakRun run = RunSoak(GetParam(), kCommands, folder.path());
  ASSERT_EQ(run.commands.size(), static_cast<std::size_t>(kCommands));
  const SoakSummary summary = Summarize({run});
  std::cout << FormatSummary(summary);
  for (const CommandRecord& command : run.commands) {
    // Bodies come from the model's own objects and the robot's state: never malformed.
    EXPECT_TRUE(command.status == 200 || command.status == 409) << command.body << " -> " << command.status;
    if (command.status == 200) {
      EXPECT_TRUE(command.answer == "succeeded" || command.answer == "failed") << command.answer;
    }
    EXPECT_EQ(command.wrongly_gone, 0) << command.body << ": an object on the table was judged gone";
    EXPECT_EQ(command.switches, 0) << command.body << ": a model id took another true object";
    // The only ghost allowed stands for a token pushed off while the robot looked elsewhere.
    EXPECT_EQ(command.ghosts, command.awaiting_look) << command.body << ": a duplicate or a ghost";
    if (command.set_down) {
      EXPECT_TRUE(command.placement_kept) << command.body << ": " << command.why;
    }
  }
  EXPECT_GT(summary.on_table, 0);
  EXPECT_LE(summary.belief_p95, 0.02) << "belief error p95 of what the camera sees";
  EXPECT_LE(summary.held_max, 0.02) << "the held object in the model against the truth";
  // Odd seeds' users push a token off the table amid the commands: it falls, and the model,
  // once the robot has looked where it was, judges it gone within 2 s.
  if (GetParam() % 2 == 1) {
    EXPECT_GE(run.pushed_off.size(), 1u) << "the user's push happened";
  }
  for (const PushedOff& off : run.pushed_off) {
    if (off.model_id.empty() || off.look_tick < 0) continue;
    EXPECT_GE(off.gone_tick, 0) << off.model_id << " never judged gone";
    EXPECT_LE(off.gone_tick - off.look_tick, 200) << off.model_id << " judged gone more than 2 s after the look";
  }

  const auto episode = folder.path() / ("soak-" + std::to_string(GetParam()) + ".db");
  const auto plan = ReplayPlanFor(episode);
  ASSERT_TRUE(plan.has_value()) << plan.error();
  ASSERT_TRUE(plan->replay.has_value());
  EXPECT_GE(plan->replay->size(), static_cast<std::size_t>(kCommands) - 5) << "every command the robot took up is logged";
  std::atomic<bool> never{false};
  const auto replayed = folder.path() / "replayed.db";
  ASSERT_TRUE(RecordScenario(*plan, replayed, never).has_value());
  EXPECT_TRUE(testing::Rows(episode) == testing::Rows(replayed)) << "the soak's episode does not replay from its log";
}

INSTANTIATE_TEST_SUITE_P(ThreeTabletops, SoakTest, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace simrip
