// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_MEDIAN_OFF_DIAGONAL_H
#define CGAL_BOF_INTERNAL_MEDIAN_OFF_DIAGONAL_H

// The scale of a late fusion by medians: the median of the distances between distinct models
// (the upper median of an even count), 1 when there is no pair or the median is 0, so that a
// division by it is always defined.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL_bof {
namespace internal {

inline double median_or_one(std::vector<double>& v)
{
  if(v.empty()) return 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2] > 0 ? v[v.size() / 2] : 1;
}

// The median of the entries above the diagonal of a distance matrix.
inline double median_off_diagonal(const Eigen::MatrixXd& D)
{
  std::vector<double> v;
  for(Eigen::Index i = 0; i < D.rows(); ++i)
    for(Eigen::Index j = i + 1; j < D.cols(); ++j) v.push_back(D(i, j));
  return median_or_one(v);
}

// The median L1 distance between the vectors of distinct models.
inline double median_pairwise_l1_distance(const std::vector<Eigen::VectorXd>& h)
{
  std::vector<double> v;
  for(std::size_t i = 0; i < h.size(); ++i)
    for(std::size_t j = i + 1; j < h.size(); ++j) v.push_back((h[i] - h[j]).lpNorm<1>());
  return median_or_one(v);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_MEDIAN_OFF_DIAGONAL_H
