// SimRip — the Hungarian assignment against brute force on small random matrices, square and
// rectangular, and its gated form against every partial matching.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sensing/assignment.hpp"

namespace simrip::sensing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

//! Least total over every injective map from the smaller side into the larger.
double BruteForceMinimum(const Eigen::MatrixXd& cost) {
  const bool wide = cost.rows() <= cost.cols();
  const Eigen::MatrixXd a = wide ? cost : Eigen::MatrixXd(cost.transpose());
  std::vector<int> columns(a.cols());
  std::iota(columns.begin(), columns.end(), 0);
  double best = kInf;
  do {  // every permutation; its first a.rows() entries are the map
    double total = 0.0;
    for (int i = 0; i < a.rows(); ++i) total += a(i, columns[i]);
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

//! Least of matched costs plus `gate` per pair not made, over every partial matching.
double BruteForceGated(const Eigen::MatrixXd& cost, double gate, int row, std::vector<bool>& taken) {
  if (row == cost.rows()) {
    return gate / 2.0 * static_cast<double>(std::count(taken.begin(), taken.end(), false));
  }
  double best = gate / 2.0 + BruteForceGated(cost, gate, row + 1, taken);
  for (int j = 0; j < cost.cols(); ++j) {
    if (taken[j] || !std::isfinite(cost(row, j))) continue;
    taken[j] = true;
    best = std::min(best, cost(row, j) + BruteForceGated(cost, gate, row + 1, taken));
    taken[j] = false;
  }
  return best;
}

TEST(AssignmentTest, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 random(5);
  std::uniform_int_distribution<int> side(1, 6);
  std::uniform_real_distribution<double> value(-3.0, 10.0);
  std::uniform_int_distribution<int> small(0, 3);  // ties are where a careless update goes wrong
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = side(random), cols = side(random);
    Eigen::MatrixXd cost(rows, cols);
    const bool integer = trial % 2 == 0;
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) cost(i, j) = integer ? small(random) : value(random);
    }
    const std::vector<int> column = MinCostAssignment(cost);
    ASSERT_EQ(column.size(), static_cast<std::size_t>(rows));
    std::set<int> used;
    double total = 0.0;
    for (int i = 0; i < rows; ++i) {
      if (column[i] < 0) continue;
      ASSERT_LT(column[i], cols);
      ASSERT_TRUE(used.insert(column[i]).second) << "column " << column[i] << " given twice";
      total += cost(i, column[i]);
    }
    EXPECT_EQ(used.size(), static_cast<std::size_t>(std::min(rows, cols))) << "every row or every column is used";
    EXPECT_NEAR(total, BruteForceMinimum(cost), 1e-9) << "trial " << trial << "\n" << cost;
  }
}

TEST(AssignmentTest, GatedMatchesBruteForceOverPartialMatchings) {
  std::mt19937_64 random(9);
  std::uniform_int_distribution<int> side(0, 5);
  std::uniform_real_distribution<double> value(0.0, 20.0);
  constexpr double kGate = 9.0;
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = side(random), cols = side(random);
    Eigen::MatrixXd cost(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) cost(i, j) = (i + j + trial) % 5 == 0 ? kInf : value(random);
    }
    const auto pairs = GatedAssignment(cost, kGate);
    std::set<int> rows_used, cols_used;
    double total = 0.0;
    for (const auto& [i, j] : pairs) {
      ASSERT_TRUE(rows_used.insert(i).second);
      ASSERT_TRUE(cols_used.insert(j).second);
      EXPECT_LE(cost(i, j), kGate) << "a pair dearer than the gate was made";
      total += cost(i, j);
    }
    EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
    total += kGate / 2.0 * static_cast<double>(rows - pairs.size() + cols - pairs.size());
    std::vector<bool> taken(cols, false);
    EXPECT_NEAR(total, BruteForceGated(cost, kGate, 0, taken), 1e-9) << "trial " << trial << "\n" << cost;
  }
}

TEST(AssignmentTest, GatedChoosesJointlyNotGreedily) {
  // Greedy takes the cheapest pair (0, 0) and then cannot match row 1 within the gate; the
  // joint optimum matches both rows.
  Eigen::MatrixXd cost(2, 2);
  cost << 1.0, 2.0,
          3.0, 20.0;
  const auto pairs = GatedAssignment(cost, 10.0);
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
}

TEST(AssignmentTest, EmptyAndBadInputs) {
  EXPECT_TRUE(MinCostAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(MinCostAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  EXPECT_TRUE(GatedAssignment(Eigen::MatrixXd(0, 0), 1.0).empty());
  EXPECT_THROW(MinCostAssignment(Eigen::MatrixXd::Constant(2, 2, kInf)), std::invalid_argument);
  EXPECT_THROW(GatedAssignment(Eigen::MatrixXd::Constant(1, 1, std::nan("")), 1.0), std::invalid_argument);
  EXPECT_THROW(GatedAssignment(Eigen::MatrixXd::Constant(1, 1, -kInf), 1.0), std::invalid_argument);
  EXPECT_THROW(GatedAssignment(Eigen::MatrixXd::Zero(1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(GatedAssignment(Eigen::MatrixXd::Zero(1, 1), kInf), std::invalid_argument);
}

}  // namespace
}  // namespace simrip::sensing
