// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_INTERNAL_HKS_BAG_OF_FEATURES_IMPL_H
#define CGAL_BOF_BASELINES_INTERNAL_HKS_BAG_OF_FEATURES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Baselines/hks_bag_of_features.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Baselines/hks_bag_of_features.h>

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace CGAL_bof {

CGAL_BOF_INLINE Eigen::MatrixXd Hks_vocabulary::signatures(const Laplace_beltrami_eigenbasis& basis, double time_scale) const
{
  std::vector<double> t = times;
  for(double& x : t) x *= time_scale;
  Eigen::MatrixXd s = heat_kernel_signatures(basis, t, true);
  return s.array().max(1e-300).log().matrix();
}

CGAL_BOF_INLINE Eigen::VectorXd Hks_vocabulary::histogram(const Laplace_beltrami_eigenbasis& basis, double time_scale) const
{
  const Eigen::MatrixXd s = signatures(basis, time_scale);
  const Eigen::Index K = words.rows(), m = words.cols();
  Eigen::VectorXd h = Eigen::VectorXd::Zero(K);
  Eigen::VectorXd w(K);
  double total = 0;
  for(Eigen::Index v = 0; v < s.rows(); ++v)
  {
    const double a = basis.mass()[v];
    total += a;
    if(!soft)
    {
      const Eigen::RowVectorXd x = s.row(v);
      h[internal::nearest_center(words, x.data(), m)] += a;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for(Eigen::Index k = 0; k < K; ++k)
    {
      w[k] = (words.row(k) - s.row(v)).squaredNorm();
      best = std::min(best, w[k]);
    }
    // subtract the smallest exponent for stability
    double sum = 0;
    for(Eigen::Index k = 0; k < K; ++k)
    {
      w[k] = std::exp(-(w[k] - best) / (2 * sigma * sigma));
      sum += w[k];
    }
    h += (a / sum) * w;
  }
  if(total > 0) h = h / total;
  internal::check_finite(h, "HKS bag of features", "a bin of the histogram");
  return h;
}

CGAL_BOF_INLINE std::vector<double> hks_time_scales(double range)
{
  if(!(range >= 1) || !std::isfinite(range))
    throw Invalid_input("HKS bag of features", "the time-scale range must be a finite number >= 1, got " + std::to_string(range));
  const int steps = static_cast<int>(std::ceil(std::log(range) / std::log(1.1) - 1e-9));
  std::vector<double> s(1, 1.0);
  for(int i = 1; i <= steps; ++i) s.push_back(std::pow(range, double(i) / steps));
  return s;
}

CGAL_BOF_INLINE double Hks_scale_search_distance::one_sided(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
{
  double best = (a - b).lpNorm<1>();
  if(tolerance > 0)
    for(int i = 1; i <= 8; ++i)
    {
      const double alpha = 1 - 0.05 * i;
      best = std::min(best, (alpha * a - b).lpNorm<1>() - tolerance * (1 - alpha));
    }
  return best;
}

CGAL_BOF_INLINE double Hks_scale_search_distance::pair(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
{
  return tolerance > 0 ? std::min(one_sided(a, b), one_sided(b, a)) : (a - b).lpNorm<1>();
}

CGAL_BOF_INLINE double Hks_scale_search_distance::operator()(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) const
{
  if(a.empty() || b.empty() || a[0].size() != b[0].size())
    throw Invalid_input("HKS distance", "the two models need histograms of the same size at scale 1");
  double best = pair(a[0], b[0]);
  for(std::size_t s = 1; s < a.size() && s < b.size(); ++s) best = std::min({best, pair(a[0], b[s]), pair(a[s], b[0])});
  return std::max(0.0, best);
}

namespace internal {

CGAL_BOF_INLINE Hks_vocabulary build_hks_vocabulary_with_options(const std::vector<const Laplace_beltrami_eigenbasis*>& ptr,
                                                                 const Hks_vocabulary_options& o)
{
  const std::size_t m = o.number_of_hks_times;
  const int K = o.number_of_words;
  const std::size_t per_model = o.samples_per_model;
  const bool soft = o.soft_assignment;
  const int restarts = o.number_of_restarts;
  const int iterations = o.number_of_iterations;
  const std::uint64_t seed = o.seed;
  const std::size_t threads = o.number_of_threads;

  std::vector<double> l2, lmax;
  for(const Laplace_beltrami_eigenbasis* b : ptr)
  {
    const Laplace_beltrami_eigenbasis& basis = *b;
    if(basis.size() < 3) throw Invalid_input("HKS bag of features", "an eigenbasis has fewer than 3 eigenpairs");
    l2.push_back(basis.eigenvalue(1));
    lmax.push_back(basis.eigenvalue(basis.size() - 1));
  }
  if(l2.empty()) throw Invalid_input("HKS bag of features", "the database is empty");
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  Hks_vocabulary voc;
  voc.soft = soft;
  voc.times = logarithmic_times(4 * std::log(10.0) / median(lmax), 4 * std::log(10.0) / median(l2), m);
  internal::check_finite(voc.times.begin(), voc.times.end(), "HKS bag of features", "a diffusion time (from the median eigenvalues)");

  // Training samples.
  std::vector<Eigen::MatrixXd> per;
  std::size_t total = 0, model = 0;
  for(const Laplace_beltrami_eigenbasis* b : ptr)
  {
    const Eigen::MatrixXd s = voc.signatures(*b);
    const std::size_t n = static_cast<std::size_t>(s.rows());
    std::vector<std::size_t> idx(n);
    for(std::size_t i = 0; i < n; ++i) idx[i] = i;
    internal::Random rng(internal::Random::derive(seed, model++));
    const std::size_t take = std::min(n, per_model);
    for(std::size_t i = 0; i < take; ++i) std::swap(idx[i], idx[i + static_cast<std::size_t>(rng.below(n - i))]);
    Eigen::MatrixXd t(static_cast<Eigen::Index>(take), s.cols());
    for(std::size_t i = 0; i < take; ++i) t.row(static_cast<Eigen::Index>(i)) = s.row(static_cast<Eigen::Index>(idx[i]));
    total += take;
    per.push_back(std::move(t));
  }
  internal::Row_matrix X(static_cast<Eigen::Index>(total), static_cast<Eigen::Index>(m));
  Eigen::Index row = 0;
  for(const auto& t : per)
  {
    X.block(row, 0, t.rows(), t.cols()) = t;
    row += t.rows();
  }
  internal::Kmeans_result km = internal::kmeans(X, K, restarts, iterations, internal::Random::derive(seed, 1u << 30), threads);
  voc.words = std::move(km.centers);
  std::vector<double> nearest(static_cast<std::size_t>(X.rows()));
  for(Eigen::Index i = 0; i < X.rows(); ++i)
  {
    double sq;
    internal::nearest_center(voc.words, X.data() + i * X.cols(), X.cols(), &sq);
    nearest[static_cast<std::size_t>(i)] = std::sqrt(sq);
  }
  voc.sigma = std::max(1e-12, median(nearest));
  internal::check_finite(voc.words, "HKS bag of features", "a coordinate of a word (word, time)");
  internal::check_finite(voc.sigma, "HKS bag of features", "the soft-assignment bandwidth");
  return voc;
}

CGAL_BOF_INLINE Eigen::MatrixXd compute_hks_distance_matrix_with_options(const std::vector<const Laplace_beltrami_eigenbasis*>& ptr,
                                                                         const Hks_vocabulary& vocabulary,
                                                                         const Hks_distance_matrix_options& o)
{
  const double range = o.time_scale_range;
  Hks_scale_search_distance distance;
  distance.tolerance = o.partial_tolerance;
  if(!(distance.tolerance >= 0 && distance.tolerance <= 1))
    throw Invalid_input("HKS bag of features", "the partial tolerance must be in [0, 1]");
  const std::size_t threads = o.number_of_threads;
  const std::vector<double> scales = hks_time_scales(range);
  std::vector<std::vector<Eigen::VectorXd>> h(ptr.size());
  internal::parallel_for(ptr.size(), threads, [&](std::size_t i) {
    for(double s : scales) h[i].push_back(vocabulary.histogram(*ptr[i], s));
  });
  return compute_distance_matrix(h, parameters::histogram_distance(distance).number_of_threads(threads));
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_BASELINES_INTERNAL_HKS_BAG_OF_FEATURES_IMPL_H
