// SimRip — matching the truth's objects to the model's, one to one: the assignment with the
// most pairs within a distance, and of those the least total distance (the Hungarian method of
// sensing/assignment.hpp),
// so a model object can stand for one true object at most and a duplicate shows as unmatched.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace simrip {

//! The centimetres of the measures: a model object within 3 cm of a true one is it.
inline constexpr double kMatchDistance = 0.03;

struct Matching {
  std::vector<std::pair<int, int>> pairs;  //!< (true index, model index), by true index
  std::vector<int> unmatched_true;         //!< true objects no model object stands for
  std::vector<int> unmatched_model;        //!< model objects standing for no true object: ghosts, duplicates
  //! The model index paired with true object `t`, or -1.
  int ModelOf(int t) const;
  //! The true index paired with model object `m`, or -1.
  int TrueOf(int m) const;
};

//! The one-to-one matching of `truth` to `model` positions with pairs at most `max_distance`
//! apart: as many pairs as any such matching has, at the least total distance.
Matching MatchOneToOne(const std::vector<Eigen::Vector3d>& truth, const std::vector<Eigen::Vector3d>& model,
                       double max_distance = kMatchDistance);

}  // namespace simrip
