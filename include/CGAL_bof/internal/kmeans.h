// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_KMEANS_H
#define CGAL_BOF_INTERNAL_KMEANS_H

// Euclidean k-means (k-means++ seeding, Lloyd iterations, restarts), deterministic for a seed and
// independent of the number of threads: each restart is a sequential computation with its own
// random stream; restarts run in parallel; the restart with the lowest within-cluster sum of
// squares wins (ties: the lower restart index). No label is ever used.

#include <CGAL_bof/config.h>
#include <CGAL_bof/internal/random.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL_bof {
namespace internal {

typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Row_matrix;

struct Kmeans_result
{
  Row_matrix centers;       // k x d
  std::vector<int> labels;  // n
  double inertia = 0;       // within-cluster sum of squared distances
  int restart = 0;          // which restart won
  int iterations = 0;       // Lloyd iterations of the winning restart
};

// The nearest centre of x (the first of equal distances), its squared distance in *best_sq and
// the second smallest squared distance in *second_sq (infinite for one centre).
inline int nearest_center(const Row_matrix& centers, const double* x, Eigen::Index d, double* best_sq = nullptr,
                          double* second_sq = nullptr)
{
  int best = 0;
  double bd = std::numeric_limits<double>::infinity(), second = bd;
  for(Eigen::Index c = 0; c < centers.rows(); ++c)
  {
    const double* p = centers.data() + c * d;
    double s = 0;
    for(Eigen::Index j = 0; j < d; ++j)
    {
      const double t = x[j] - p[j];
      s += t * t;
    }
    if(s < bd)
    {
      second = bd;
      bd = s;
      best = static_cast<int>(c);
    }
    else if(s < second)
      second = s;
  }
  if(best_sq) *best_sq = bd;
  if(second_sq) *second_sq = second;
  return best;
}

// One k-means++ run with the random stream `seed`; its assignment steps on `threads` threads.
CGAL_BOF_INLINE Kmeans_result kmeans_single(const Row_matrix& X, int k, int max_iterations, std::uint64_t seed,
                                            std::size_t threads = 1);

// k clusters of the rows of X; `restarts` independent k-means++ runs.
CGAL_BOF_INLINE Kmeans_result kmeans(const Row_matrix& X, int k, int restarts, int max_iterations, std::uint64_t seed,
                                     std::size_t threads = 0);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/internal/kmeans_impl.h>
#endif

#endif // CGAL_BOF_INTERNAL_KMEANS_H
