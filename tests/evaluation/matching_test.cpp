// SimRip — tests of one-to-one matching: the most pairs within 3 cm, at the least distance,
// duplicates and ghosts left over, nothing farther than 3 cm paired.
#include "evaluation/matching.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(MatchingTest, OneToOnePairsWhatAGreedyMatchWouldMiss) {
  // Model object 0 is nearest true object 0, but only it can stand for true object 1 as well:
  // the greedy choice would leave true object 1 without a partner.
  const std::vector<Eigen::Vector3d> truth = {{0.0, 0.0, 0.0}, {0.035, 0.0, 0.0}};
  const std::vector<Eigen::Vector3d> model = {{0.012, 0.0, 0.0}, {-0.015, 0.0, 0.0}};
  const Matching matching = MatchOneToOne(truth, model);
  EXPECT_EQ(matching.pairs, (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
  EXPECT_TRUE(matching.unmatched_true.empty());
  EXPECT_TRUE(matching.unmatched_model.empty());
  EXPECT_EQ(matching.ModelOf(1), 0);
  EXPECT_EQ(matching.TrueOf(1), 0);
}

TEST(MatchingTest, ADuplicateAndAGhostAreLeftOverAndNothingFartherThanThreeCentimetresIsPaired) {
  const std::vector<Eigen::Vector3d> truth = {{0.1, 0.1, 0.0}, {-0.2, 0.0, 0.0}};
  const std::vector<Eigen::Vector3d> model = {{0.105, 0.1, 0.0},   // true 0
                                              {0.09, 0.11, 0.0},   // true 0 again: a duplicate
                                              {0.3, 0.3, 0.0},     // nothing: a ghost
                                              {-0.2, 0.031, 0.0}};  // 3.1 cm from true 1
  const Matching matching = MatchOneToOne(truth, model);
  EXPECT_EQ(matching.pairs, (std::vector<std::pair<int, int>>{{0, 0}}));
  EXPECT_EQ(matching.unmatched_true, std::vector<int>{1});
  EXPECT_EQ(matching.unmatched_model, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(matching.ModelOf(1), -1);
}

TEST(MatchingTest, EmptySidesMatchNothing) {
  const Matching none = MatchOneToOne({}, {{0.0, 0.0, 0.0}});
  EXPECT_TRUE(none.pairs.empty());
  EXPECT_EQ(none.unmatched_model, std::vector<int>{0});
  EXPECT_EQ(MatchOneToOne({{0.0, 0.0, 0.0}}, {}).unmatched_true, std::vector<int>{0});
}

}  // namespace
}  // namespace simrip
