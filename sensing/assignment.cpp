// SimRip — Kuhn–Munkres with row and column potentials (the shortest-augmenting-path form).
#include "sensing/assignment.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace simrip::sensing {
namespace {

//! Rows ≤ columns. One augmenting path per row along reduced costs a(i, j) − u(i) − v(j),
//! which stay ≥ 0; indices are 1-based so that column 0 can stand for "no column yet".
std::vector<int> AssignRows(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    row_of[0] = i;
    int j0 = 0;
    std::vector<double> min_reduced(m + 1, kInf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = row_of[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_reduced[j]) {
          min_reduced[j] = reduced;
          way[j] = j0;
        }
        if (min_reduced[j] < delta) {
          delta = min_reduced[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          min_reduced[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {  // flip the path back to its root
      const int j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (row_of[j] != 0) column[row_of[j] - 1] = j - 1;
  }
  return column;
}

}  // namespace

std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("MinCostAssignment: every cost must be finite");
  if (cost.rows() <= cost.cols()) return AssignRows(cost);
  const std::vector<int> row_of_column = AssignRows(cost.transpose());
  std::vector<int> column(cost.rows(), -1);
  for (int j = 0; j < static_cast<int>(row_of_column.size()); ++j) column[row_of_column[j]] = j;
  return column;
}

std::vector<std::pair<int, int>> GatedAssignment(const Eigen::MatrixXd& cost, double gate) {
  if (!(gate > 0.0) || !std::isfinite(gate)) throw std::invalid_argument("GatedAssignment: the gate must be positive");
  if (cost.hasNaN() || (cost.array() == -std::numeric_limits<double>::infinity()).any()) {
    throw std::invalid_argument("GatedAssignment: a cost is NaN or -inf");
  }
  const int n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  // Square (n + m): rows are the n rows then m "leave column j unmatched" rows; columns are the
  // m columns then n "leave row i unmatched" columns. A forbidden entry costs more than the
  // all-unmatched assignment, which is always feasible, so it is never chosen.
  const double forbidden = (n + m + 1) * gate;
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Constant(n + m, n + m, forbidden);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (cost(i, j) <= gate) augmented(i, j) = cost(i, j);
    }
    augmented(i, m + i) = gate / 2.0;
  }
  for (int j = 0; j < m; ++j) augmented(n + j, j) = gate / 2.0;
  augmented.bottomRightCorner(m, n).setZero();  // dummy to dummy: nothing to pay
  const std::vector<int> column = AssignRows(augmented);
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    if (column[i] < m) pairs.emplace_back(i, column[i]);
  }
  return pairs;
}

}  // namespace simrip::sensing
