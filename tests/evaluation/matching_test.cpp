// SimRip — tests of one-to-one matching: the least-cost assignment against brute force on
// seeded random instances, and the matching's promises (most pairs within 3 cm, duplicates
// and ghosts left over, nothing farther than 3 cm paired).
#include "evaluation/matching.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace simrip {
namespace {

double TotalCost(const std::vector<std::vector<double>>& cost, const std::vector<int>& assignment) {
  double total = 0.0;
  for (std::size_t row = 0; row < cost.size(); ++row) total += cost[row][assignment[row]];
  return total;
}

double BruteForceBest(const std::vector<std::vector<double>>& cost) {
  std::vector<int> order(cost.size());
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    best = std::min(best, TotalCost(cost, order));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(MatchingTest, TheAssignmentIsAPermutationOfLeastCostOnRandomMatrices) {
  std::mt19937 random(16);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 7;
    std::vector<std::vector<double>> cost(n, std::vector<double>(n));
    for (auto& row : cost) {
      for (double& c : row) c = trial % 3 == 0 ? std::floor(value(random)) : value(random);  // ties too
    }
    const std::vector<int> assignment = MinimumCostAssignment(cost);
    std::vector<int> columns = assignment;
    std::sort(columns.begin(), columns.end());
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    ASSERT_EQ(columns, all) << "trial " << trial << ": not a permutation";
    EXPECT_NEAR(TotalCost(cost, assignment), BruteForceBest(cost), 1e-9) << "trial " << trial;
  }
}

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
  EXPECT_TRUE(MinimumCostAssignment({}).empty());
}

}  // namespace
}  // namespace simrip
