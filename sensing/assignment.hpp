// SimRip — minimum-cost assignment (Hungarian / Kuhn–Munkres, O(n²m)) for the handful of
// objects and regions of a tabletop frame, and its gated form: a pair is matched only when
// that is cheaper than leaving both sides unmatched.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace simrip::sensing {

//! The column given to each row, −1 for rows left over when there are more rows than columns,
//! such that the sum of the chosen costs is least. Every cost must be finite; throws
//! std::invalid_argument otherwise.
std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost);

//! (row, column) pairs, in row order, minimising the total of the matched costs plus `gate`
//! for every pair not made: each unmatched row and each unmatched column costs gate / 2. So no
//! pair costing more than `gate` is ever made, and the rest are chosen jointly, not greedily.
//! Costs above the gate may be +∞. Throws std::invalid_argument on a NaN or −∞ cost, or a gate
//! that is not positive and finite.
std::vector<std::pair<int, int>> GatedAssignment(const Eigen::MatrixXd& cost, double gate);

}  // namespace simrip::sensing
