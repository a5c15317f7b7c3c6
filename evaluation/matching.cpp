#include "evaluation/matching.hpp"

#include <algorithm>
#include <limits>

namespace simrip {

int Matching::ModelOf(int t) const {
  for (const auto& [true_index, model_index] : pairs) {
    if (true_index == t) return model_index;
  }
  return -1;
}

int Matching::TrueOf(int m) const {
  for (const auto& [true_index, model_index] : pairs) {
    if (model_index == m) return true_index;
  }
  return -1;
}

std::vector<int> MinimumCostAssignment(const std::vector<std::vector<double>>& cost) {
  // The Hungarian method with potentials, rows added one at a time (O(n^3)); index 0 of the
  // working arrays is a virtual column that starts each row's augmenting path.
  const int n = static_cast<int>(cost.size());
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> row_potential(n + 1, 0.0), column_potential(n + 1, 0.0);
  std::vector<int> row_of_column(n + 1, 0), previous(n + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of_column[0] = row;
    int column = 0;
    std::vector<double> slack(n + 1, kInfinity);
    std::vector<bool> used(n + 1, false);
    do {
      used[column] = true;
      const int current_row = row_of_column[column];
      double delta = kInfinity;
      int next = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double reduced = cost[current_row - 1][j - 1] - row_potential[current_row] - column_potential[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          previous[j] = column;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          row_potential[row_of_column[j]] += delta;
          column_potential[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      column = next;
    } while (row_of_column[column] != 0);
    do {  // flip the augmenting path back to its start
      const int from = previous[column];
      row_of_column[column] = row_of_column[from];
      column = from;
    } while (column != 0);
  }
  std::vector<int> assignment(n, -1);
  for (int j = 1; j <= n; ++j) {
    if (row_of_column[j] > 0) assignment[row_of_column[j] - 1] = j - 1;
  }
  return assignment;
}

Matching MatchOneToOne(const std::vector<Eigen::Vector3d>& truth, const std::vector<Eigen::Vector3d>& model,
                       double max_distance) {
  const int n = static_cast<int>(std::max(truth.size(), model.size()));
  // A pair too far apart costs more than any n pairs within reach, so the least total cost
  // first has the most pairs within reach. Padding rows and columns cost that too.
  const double too_far = max_distance * (n + 1) + 1.0;
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, too_far));
  for (std::size_t t = 0; t < truth.size(); ++t) {
    for (std::size_t m = 0; m < model.size(); ++m) {
      const double distance = (truth[t] - model[m]).norm();
      if (distance <= max_distance) cost[t][m] = distance;
    }
  }
  const std::vector<int> assignment = MinimumCostAssignment(cost);
  Matching matching;
  std::vector<bool> model_matched(model.size(), false);
  for (int t = 0; t < static_cast<int>(truth.size()); ++t) {
    const int m = assignment[t];
    if (m >= 0 && m < static_cast<int>(model.size()) && cost[t][m] < too_far) {
      matching.pairs.emplace_back(t, m);
      model_matched[m] = true;
    } else {
      matching.unmatched_true.push_back(t);
    }
  }
  for (int m = 0; m < static_cast<int>(model.size()); ++m) {
    if (!model_matched[m]) matching.unmatched_model.push_back(m);
  }
  return matching;
}

}  // namespace simrip
