#include "evaluation/matching.hpp"

#include <algorithm>

#include "sensing/assignment.hpp"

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

Matching MatchOneToOne(const std::vector<Eigen::Vector3d>& truth, const std::vector<Eigen::Vector3d>& model,
                       double max_distance) {
  const int n = static_cast<int>(std::max(truth.size(), model.size()));
  // A pair too far apart costs more than any n pairs within reach, so the least total cost
  // first has the most pairs within reach. Padding rows and columns cost that too.
  const double too_far = max_distance * (n + 1) + 1.0;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, n, too_far);
  for (std::size_t t = 0; t < truth.size(); ++t) {
    for (std::size_t m = 0; m < model.size(); ++m) {
      const double distance = (truth[t] - model[m]).norm();
      if (distance <= max_distance) cost(t, m) = distance;
    }
  }
  const std::vector<int> assignment = sensing::MinCostAssignment(cost);
  Matching matching;
  std::vector<bool> model_matched(model.size(), false);
  for (int t = 0; t < static_cast<int>(truth.size()); ++t) {
    const int m = assignment[t];
    if (m >= 0 && m < static_cast<int>(model.size()) && cost(t, m) < too_far) {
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
