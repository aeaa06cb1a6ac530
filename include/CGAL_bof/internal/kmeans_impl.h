// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_KMEANS_IMPL_H
#define CGAL_BOF_INTERNAL_KMEANS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/internal/kmeans.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/internal/kmeans.h>

#include <CGAL_bof/internal/parallel_for.h>

#include <algorithm>

namespace CGAL_bof {
namespace internal {

// Calls f(begin, end) on consecutive blocks of [0, n) on `threads` threads. Every per-point result
// is written to its own slot and reduced afterwards in point order, so the outcome does not
// depend on the number of threads.
template <class F>
void parallel_blocks(Eigen::Index n, std::size_t threads, const F& f)
{
  const Eigen::Index block = 2048;
  const std::size_t blocks = static_cast<std::size_t>((n + block - 1) / block);
  parallel_for(blocks, blocks > 1 ? threads : 1, [&](std::size_t b) {
    const Eigen::Index begin = static_cast<Eigen::Index>(b) * block;
    f(begin, std::min(n, begin + block));
  });
}

CGAL_BOF_INLINE Kmeans_result kmeans_single(const Row_matrix& X, int k, int max_iterations, std::uint64_t seed,
                                            std::size_t threads)
{
  const Eigen::Index n = X.rows(), d = X.cols();
  Kmeans_result r;
  Random rng(seed);
  r.centers.resize(k, d);
  // k-means++ seeding
  std::vector<double> dist(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  Eigen::Index first = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
  r.centers.row(0) = X.row(first);
  for(int c = 1; c < k; ++c)
  {
    double total = 0;
    const double* pc = r.centers.data() + (c - 1) * d;
    parallel_blocks(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
      for(Eigen::Index i = begin; i < end; ++i)
      {
        double s = 0;
        for(Eigen::Index j = 0; j < d; ++j)
        {
          const double t = X(i, j) - pc[j];
          s += t * t;
        }
        dist[static_cast<std::size_t>(i)] = std::min(dist[static_cast<std::size_t>(i)], s);
      }
    });
    for(Eigen::Index i = 0; i < n; ++i) total += dist[static_cast<std::size_t>(i)];
    Eigen::Index pick = n - 1;
    if(total > 0)
    {
      double target = rng.uniform() * total, acc = 0;
      for(Eigen::Index i = 0; i < n; ++i)
      {
        acc += dist[static_cast<std::size_t>(i)];
        if(acc >= target && dist[static_cast<std::size_t>(i)] > 0) { pick = i; break; }
      }
    }
    else
      pick = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
    r.centers.row(c) = X.row(pick);
  }
  // Lloyd, with Hamerly's bounds (J. Drake's and G. Hamerly's "Making k-means even faster", SDM
  // 2010): a point whose upper bound u on the distance to its centre is below both its lower
  // bound l on the distance to any other centre and half the distance from its centre to the
  // nearest other one cannot change centre, and is skipped. The bounds are kept with a relative
  // slack of 1e-9, far above the rounding of the distances, so a point is skipped only if the
  // exact comparison of nearest_center() would keep its centre too: the labels, hence the centres,
  // are those of the plain Lloyd iteration, bit for bit (test `KmeansBoundsGiveTheLloydResult`).
  r.labels.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> sq(static_cast<std::size_t>(n), 0);
  std::vector<double> upper(static_cast<std::size_t>(n), 0), lower(static_cast<std::size_t>(n), 0);
  std::vector<double> half_gap(static_cast<std::size_t>(k), 0), drift(static_cast<std::size_t>(k), 0);
  Row_matrix sums(k, d), previous(k, d);
  std::vector<int> counts(static_cast<std::size_t>(k));
  std::vector<char> block_changed;
  const double slack = 1e-9;
  const auto squared_distance = [&](const double* x, int c) {
    const double* p = r.centers.data() + c * d;
    double s = 0;
    for(Eigen::Index j = 0; j < d; ++j)
    {
      const double t = x[j] - p[j];
      s += t * t;
    }
    return s;
  };
  for(int it = 0; it < max_iterations; ++it)
  {
    // Half the distance from each centre to its nearest other centre.
    for(int c = 0; c < k; ++c)
    {
      double m = std::numeric_limits<double>::infinity();
      for(int e = 0; e < k; ++e)
        if(e != c) m = std::min(m, (r.centers.row(c) - r.centers.row(e)).squaredNorm());
      half_gap[static_cast<std::size_t>(c)] = 0.5 * std::sqrt(m);
    }
    block_changed.assign(static_cast<std::size_t>(n / 2048 + 1), 0);
    parallel_blocks(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
      char& ch = block_changed[static_cast<std::size_t>(begin / 2048)];
      for(Eigen::Index i = begin; i < end; ++i)
      {
        const std::size_t ui = static_cast<std::size_t>(i);
        const double* x = X.data() + i * d;
        const int a = r.labels[ui];
        if(a >= 0)
        {
          const double bound = std::max(half_gap[static_cast<std::size_t>(a)], lower[ui]) * (1 - slack);
          if(upper[ui] * (1 + slack) < bound) continue;
          upper[ui] = std::sqrt(squared_distance(x, a)); // tightened
          if(upper[ui] * (1 + slack) < bound) continue;
        }
        double second = std::numeric_limits<double>::infinity();
        const int c = nearest_center(r.centers, x, d, &sq[ui], &second);
        upper[ui] = std::sqrt(sq[ui]);
        lower[ui] = std::sqrt(second);
        if(c != a) { ch = 1; r.labels[ui] = c; }
      }
    });
    const bool changed = std::find(block_changed.begin(), block_changed.end(), char(1)) != block_changed.end();
    r.iterations = it + 1;
    if(!changed && it > 0) break;
    sums.setZero();
    std::fill(counts.begin(), counts.end(), 0);
    for(Eigen::Index i = 0; i < n; ++i)
    {
      const int c = r.labels[static_cast<std::size_t>(i)];
      sums.row(c) += X.row(i);
      ++counts[static_cast<std::size_t>(c)];
    }
    if(std::find(counts.begin(), counts.end(), 0) != counts.end())
      // The empty-cluster rule needs every point's squared distance to its centre, which the
      // skipped points did not recompute: computed here as the plain iteration had it.
      parallel_blocks(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
        for(Eigen::Index i = begin; i < end; ++i)
          sq[static_cast<std::size_t>(i)] = squared_distance(X.data() + i * d, r.labels[static_cast<std::size_t>(i)]);
      });
    previous = r.centers;
    for(int c = 0; c < k; ++c)
    {
      if(counts[static_cast<std::size_t>(c)] > 0)
        r.centers.row(c) = sums.row(c) / double(counts[static_cast<std::size_t>(c)]);
      else
      {
        // empty cluster: move it to the point farthest from its centre
        const auto worst = std::max_element(sq.begin(), sq.end()) - sq.begin();
        r.centers.row(c) = X.row(static_cast<Eigen::Index>(worst));
        sq[static_cast<std::size_t>(worst)] = 0;
      }
    }
    // The bounds follow the centres: u grows by its centre's move, l shrinks by the largest move.
    double largest = 0;
    for(int c = 0; c < k; ++c)
    {
      drift[static_cast<std::size_t>(c)] = std::sqrt((r.centers.row(c) - previous.row(c)).squaredNorm());
      largest = std::max(largest, drift[static_cast<std::size_t>(c)]);
    }
    parallel_blocks(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
      for(Eigen::Index i = begin; i < end; ++i)
      {
        const std::size_t ui = static_cast<std::size_t>(i);
        upper[ui] += drift[static_cast<std::size_t>(r.labels[ui])];
        lower[ui] = std::max(0.0, lower[ui] - largest);
      }
    });
  }
  parallel_blocks(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
    for(Eigen::Index i = begin; i < end; ++i)
      r.labels[static_cast<std::size_t>(i)] = nearest_center(r.centers, X.data() + i * d, d, &sq[static_cast<std::size_t>(i)]);
  });
  r.inertia = 0;
  for(Eigen::Index i = 0; i < n; ++i) r.inertia += sq[static_cast<std::size_t>(i)];
  return r;
}

CGAL_BOF_INLINE Kmeans_result kmeans(const Row_matrix& X, int k, int restarts, int max_iterations, std::uint64_t seed,
                                     std::size_t threads)
{
  k = std::max(1, std::min<int>(k, static_cast<int>(X.rows())));
  restarts = std::max(1, restarts);
  std::vector<Kmeans_result> runs(static_cast<std::size_t>(restarts));
  // Restarts in parallel, each one's assignment steps too (nested loops share the threads).
  // The result does not depend on how the work is spread.
  parallel_for(static_cast<std::size_t>(restarts), threads, [&](std::size_t r) {
    runs[r] = kmeans_single(X, k, max_iterations, Random::derive(seed, r), threads);
    runs[r].restart = static_cast<int>(r);
  });
  std::size_t best = 0;
  for(std::size_t r = 1; r < runs.size(); ++r)
    if(runs[r].inertia < runs[best].inertia) best = r;
  return std::move(runs[best]);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_KMEANS_IMPL_H
