// SimRip — every placement carried out in the plant on seeded tables: the held token settles
// where the relation says, judged on the truth, and the arm strikes nothing else.
#include "soak/placement_trials.hpp"

#include <string>

#include <gtest/gtest.h>

namespace simrip {
namespace {

class PlacementTrialsTest : public ::testing::TestWithParam<Placement> {};

TEST_P(PlacementTrialsTest, TheHeldTokenSettlesWhereTheRelationSaysStrikingNothingElse) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(std::string(PlacementName(GetParam())) + ", table " + std::to_string(seed));
    const PlacementTrial trial = RunPlacementTrial(GetParam(), seed * 7919 + static_cast<std::uint64_t>(GetParam()));
    EXPECT_EQ(trial.refused, "");
    EXPECT_EQ(trial.failed, "");
    EXPECT_TRUE(trial.verdict.right) << trial.verdict.why;
    for (const std::string& strike : trial.strikes) ADD_FAILURE() << strike;
    EXPECT_GT(trial.put_seconds, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRelation, PlacementTrialsTest,
                         ::testing::Values(Placement::kOn, Placement::kNextTo, Placement::kLeftOf, Placement::kRightOf,
                                           Placement::kInFrontOf, Placement::kBehind, Placement::kBetween,
                                           Placement::kAwayFrom, Placement::kOtherSideOf),
                         [](const ::testing::TestParamInfo<Placement>& info) { return std::string(PlacementName(info.param)); });

}  // namespace
}  // namespace simrip
