// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_DISTANCE_MATRIX_H
#define CGAL_BOF_RETRIEVAL_DISTANCE_MATRIX_H

/// \file distance_matrix.h
/// Stage 8: the distance matrix of a collection of descriptors (histograms, or anything a
/// distance function accepts), computed on several threads.
///
/// Conventions:
/// - `compute_distance_matrix(descriptors)` returns the N × N matrix D with D(i, j) = d(x_i, x_j)
///   for i < j, D(j, i) = D(i, j) (the distance is evaluated once per unordered pair, so D is
///   exactly symmetric even for a distance that is not) and D(i, i) = 0 (never evaluated).
/// - `compute_cross_distance_matrix(queries, database)` returns the Q × N matrix
///   D(q, j) = d(query_q, database_j) (row = query), e.g. for partial queries.
/// - Rows and columns follow the order of the input ranges. Write the matrix with
///   `write_psb_matrix()` in the order of the `.cla` file (`Dataset::models`) for the PSB tools.
/// - Every entry is a pure function of its two descriptors and is computed by exactly one thread:
///   the result is bit-identical for any `number_of_threads`.
/// - The distance is called from several threads at once: its `operator() const` must be safe to
///   call concurrently (the models of histogram_distances.h are).
/// - A NaN or infinite distance is an error (`Numerical_error` naming the pair); an exception
///   thrown by the distance on any thread stops the loop and is rethrown to the caller.

#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <mutex>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Used when no progress_callback is given.
struct No_distance_progress
{
  void operator()(std::size_t, std::size_t) const {}
};

template <class Range>
std::vector<const typename std::iterator_traits<decltype(std::begin(std::declval<const Range&>()))>::value_type*>
element_pointers(const Range& range)
{
  typedef typename std::iterator_traits<decltype(std::begin(range))>::value_type Value;
  std::vector<const Value*> out;
  for(auto it = std::begin(range); it != std::end(range); ++it) out.push_back(&*it);
  return out;
}

// Runs `row_job(r)` for r = 0..rows-1 on at most `threads` threads (0: all) and calls
// `progress(done, rows)` under a mutex after each row; the first exception is rethrown.
template <class RowJob, class Progress>
void run_rows_in_parallel(std::size_t rows, std::size_t threads, const RowJob& row_job, const Progress& progress)
{
  std::mutex mutex;
  std::size_t done = 0;
  parallel_for(rows, threads, [&](std::size_t r) {
    row_job(r);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    progress(done, rows);
  });
}

template <class Distance, class A, class B>
double checked_distance(const Distance& distance, const A& a, const B& b, std::size_t i, std::size_t j,
                        const char* function)
{
  const double d = static_cast<double>(distance(a, b));
  if(!std::isfinite(d))
    check_finite(d, function, "the distance between descriptors " + std::to_string(i) + " and " + std::to_string(j));
  return d;
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofRetrieval
/// The N × N distance matrix of `descriptors` (see the file documentation): symmetric, zero
/// diagonal, rows and columns in the order of the range, identical for any number of threads.
///
/// \tparam DescriptorRange a range of descriptors (e.g. `std::vector<std::vector<double>>` of
///         histograms) whose iterators are at least forward iterators
/// \param descriptors the N descriptors
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `histogram_distance` | the distance d(x_i, x_j) | a model of `HistogramDistance`, or any callable `double(const D&, const D&)` | `L1_histogram_distance()` |
/// | `number_of_threads` | threads (0: all cores; see the manual, "Threads") | `int` | `0` |
/// | `progress_callback` | called as `f(rows_done, rows_total)` after each row, serialised by a mutex, from a worker thread | callable `void(std::size_t, std::size_t)` | none |
/// \throws Numerical_error when the distance of a pair is NaN or infinite; any exception of the distance
template <class DescriptorRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::MatrixXd compute_distance_matrix(const DescriptorRange& descriptors,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto distance = choose_parameter(get_parameter(np, internal_np::histogram_distance), L1_histogram_distance());
  const long long requested = static_cast<long long>(choose_parameter(get_parameter(np, internal_np::number_of_threads), 0));
  const std::size_t threads = requested > 0 ? static_cast<std::size_t>(requested) : 0;
  const auto progress = choose_parameter(get_parameter(np, internal_np::progress_callback), internal::No_distance_progress());

  const auto items = internal::element_pointers(descriptors);
  const std::size_t n = items.size();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  // Row i computes the pairs (i, j > i): rows are handed out in order, the long ones first.
  auto row_job = [&](std::size_t i) {
    for(std::size_t j = i + 1; j < n; ++j)
    {
      const double d = internal::checked_distance(distance, *items[i], *items[j], i, j, "compute_distance_matrix");
      D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = d;
      D(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = d;
    }
  };
  internal::run_rows_in_parallel(n, threads, row_job, progress);
  return D;
}

/// \ingroup PkgCGAL_bofRetrieval
/// The Q × N matrix of the distances from each of `queries` (rows) to each of `database`
/// (columns): D(q, j) = d(query_q, database_j). Identical for any number of threads. Use it with
/// `evaluate_query_retrieval()` for queries that are not in the database (partial retrieval).
///
/// \param queries the Q query descriptors (rows)
/// \param database the N database descriptors (columns)
/// \param np the named parameters of `compute_distance_matrix()`
/// \throws Numerical_error when the distance of a pair is NaN or infinite; any exception of the distance
template <class QueryRange, class DatabaseRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::MatrixXd compute_cross_distance_matrix(const QueryRange& queries, const DatabaseRange& database,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto distance = choose_parameter(get_parameter(np, internal_np::histogram_distance), L1_histogram_distance());
  const long long requested = static_cast<long long>(choose_parameter(get_parameter(np, internal_np::number_of_threads), 0));
  const std::size_t threads = requested > 0 ? static_cast<std::size_t>(requested) : 0;
  const auto progress = choose_parameter(get_parameter(np, internal_np::progress_callback), internal::No_distance_progress());

  const auto q_items = internal::element_pointers(queries);
  const auto d_items = internal::element_pointers(database);
  const std::size_t nq = q_items.size(), nd = d_items.size();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nq), static_cast<Eigen::Index>(nd));
  auto row_job = [&](std::size_t q) {
    for(std::size_t j = 0; j < nd; ++j)
      D(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(j)) =
          internal::checked_distance(distance, *q_items[q], *d_items[j], q, j, "compute_cross_distance_matrix");
  };
  internal::run_rows_in_parallel(nq, threads, row_job, progress);
  return D;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_RETRIEVAL_DISTANCE_MATRIX_H
