// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_INTERNAL_ICC_DISTANCE_IMPL_H
#define CGAL_BOF_BASELINES_INTERNAL_ICC_DISTANCE_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Baselines/icc_distance.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Baselines/icc_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE double min_cost_assignment(const Eigen::MatrixXd& C, std::vector<int>* match)
{
  const Eigen::Index n = C.rows(), m = C.cols();
  if(match) match->assign(static_cast<std::size_t>(n), -1);
  if(n == 0 || m == 0) return 0;
  if(n > m)
  {
    std::vector<int> by_column;
    const double total = min_cost_assignment(C.transpose(), &by_column);
    if(match)
      for(Eigen::Index j = 0; j < m; ++j) (*match)[static_cast<std::size_t>(by_column[static_cast<std::size_t>(j)])] = int(j);
    return total;
  }
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t rows = static_cast<std::size_t>(n), cols = static_cast<std::size_t>(m);
  // Rows are numbered 1..n and columns 1..m; column 0 is a virtual column holding the row being
  // inserted. owner[j] = row matched to column j (0: free); from[j] = previous column of j on
  // the search tree.
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0), slack(cols + 1);
  std::vector<std::size_t> owner(cols + 1, 0), from(cols + 1, 0);
  std::vector<char> in_tree(cols + 1);
  for(std::size_t r = 1; r <= rows; ++r)
  {
    owner[0] = r;
    std::size_t col = 0;
    std::fill(slack.begin(), slack.end(), inf);
    std::fill(in_tree.begin(), in_tree.end(), char(0));
    while(owner[col] != 0) // grow the tree until it reaches a free column
    {
      in_tree[col] = 1;
      const std::size_t row = owner[col];
      double delta = inf;
      std::size_t closest = 0;
      for(std::size_t j = 1; j <= cols; ++j)
      {
        if(in_tree[j]) continue;
        const double reduced = C(Eigen::Index(row - 1), Eigen::Index(j - 1)) - u[row] - v[j];
        if(reduced < slack[j])
        {
          slack[j] = reduced;
          from[j] = col;
        }
        if(slack[j] < delta)
        {
          delta = slack[j];
          closest = j;
        }
      }
      for(std::size_t j = 0; j <= cols; ++j)
      {
        if(in_tree[j])
        {
          u[owner[j]] += delta;
          v[j] -= delta;
        }
        else
          slack[j] -= delta;
      }
      col = closest;
    }
    while(col != 0) // flip the matching along the path back to the virtual column
    {
      const std::size_t previous = from[col];
      owner[col] = owner[previous];
      col = previous;
    }
  }
  std::vector<int> row_to_col(rows, -1);
  for(std::size_t j = 1; j <= cols; ++j)
    if(owner[j] != 0) row_to_col[owner[j] - 1] = int(j - 1);
  double total = 0;
  for(std::size_t i = 0; i < rows; ++i) total += C(Eigen::Index(i), Eigen::Index(row_to_col[i]));
  if(match) *match = std::move(row_to_col);
  return total;
}

CGAL_BOF_INLINE double icc_level_dissimilarity(const Eigen::MatrixXd& C, Icc_curve_matching matching, double penalty)
{
  const Eigen::Index na = C.rows(), nb = C.cols();
  if(na == 0 || nb == 0) return penalty;
  if(matching == Icc_curve_matching::NEAREST)
  {
    double sa = 0, sb = 0;
    for(Eigen::Index i = 0; i < na; ++i) sa += C.row(i).minCoeff();
    for(Eigen::Index j = 0; j < nb; ++j) sb += C.col(j).minCoeff();
    return 0.5 * (sa / double(na) + sb / double(nb));
  }
  const Eigen::Index larger = std::max(na, nb), smaller = std::min(na, nb);
  return (min_cost_assignment(C) + double(larger - smaller) * penalty) / double(larger);
}

CGAL_BOF_INLINE Icc_model_levels group_curves_by_level(const std::vector<int>& level_of_curve, std::size_t first_index)
{
  std::vector<std::size_t> order(level_of_curve.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return level_of_curve[a] < level_of_curve[b]; });
  Icc_model_levels g;
  for(std::size_t k = 0; k < order.size(); ++k)
  {
    const int l = level_of_curve[order[k]];
    if(g.levels.empty() || g.levels.back() != l)
    {
      g.levels.push_back(l);
      g.offsets.push_back(k);
    }
    g.curves.push_back(first_index + order[k]);
  }
  g.offsets.push_back(order.size());
  return g;
}

CGAL_BOF_INLINE void check_icc_penalty(double penalty)
{
  if(!std::isfinite(penalty) || penalty < 0)
    throw Invalid_input("ICC", "empty_level_penalty must be finite and non-negative (got " + std::to_string(penalty) + ")");
}

CGAL_BOF_INLINE Eigen::MatrixXd elastic_icc_distance_matrix(const Elastic_closed_curve_distance& d,
                                                            const std::vector<const Closed_curve_3*>& all,
                                                            const std::vector<Icc_model_levels>& models,
                                                            const Icc_matrix_options& o)
{
  const Icc_curve_matching matching = o.matching;
  const double penalty = o.penalty;
  const std::size_t sample_size = o.karcher_sample_size;
  const unsigned seed = o.seed;
  const std::size_t threads = o.number_of_threads;
  const Progress_function& progress = o.progress;

  if(o.mode == Icc_distance_mode::EXACT)
  {
    const Icc_exact_costs<Elastic_closed_curve_distance> costs(d, all);
    return icc_matrix_of(models, [&costs]() { return costs.cost(); }, matching, penalty, threads, progress);
  }

  Curve_tangent_embedding computed;
  const Curve_tangent_embedding* e = o.tangent_embedding;
  if(!e && !all.empty())
  {
    computed = compute_curve_tangent_embedding(all, parameters::curve_distance(d)
                                                        .karcher_sample_size(sample_size)
                                                        .random_seed(seed)
                                                        .number_of_threads(threads)
                                                        .progress_callback(progress));
    e = &computed;
  }
  if(e && (e->vectors.rows() != static_cast<Eigen::Index>(all.size()) || e->vectors.cols() != 3 * e->number_of_samples()))
    throw Invalid_input("ICC", "the tangent embedding has " + std::to_string(e->vectors.rows()) +
                                   " rows, the models have " + std::to_string(all.size()) + " curves");
  if(!e) // no curve at all
    return icc_matrix_of(models, []() { return [](std::size_t, std::size_t) { return 0.0; }; }, matching, penalty, threads, progress);
  const Row_matrix& V = e->vectors;
  const double scale = 1.0 / std::sqrt(double(e->number_of_samples()));
  return icc_matrix_of(
      models,
      [&V, scale]() {
        return [&V, scale](std::size_t i, std::size_t j) { return scale * (V.row(Eigen::Index(i)) - V.row(Eigen::Index(j))).norm(); };
      },
      matching, penalty, threads, progress);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_BASELINES_INTERNAL_ICC_DISTANCE_IMPL_H
