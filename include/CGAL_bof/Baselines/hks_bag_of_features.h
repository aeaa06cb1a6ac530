// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_HKS_BAG_OF_FEATURES_H
#define CGAL_BOF_BASELINES_HKS_BAG_OF_FEATURES_H

/// \file hks_bag_of_features.h
/// A ShapeGoogle-style bag of heat kernel signatures (Bronstein, Bronstein, Guibas, Ovsjanikov,
/// TOG 2011; HKS of Sun, Ovsjanikov, Guibas 2009), the strongest simple baseline of the field.
///
/// - Signature of a vertex x: `s_j(x) = log( K(t_j, x, x) / Σ_i e^{−λ_i t_j} )` at `m` times
///   (`number_of_hks_times`, default 16) spaced logarithmically over `[4 ln 10 / λ_max, 4 ln 10 / λ_2]`,
///   where λ_2 and λ_max (the largest computed eigenvalue) are the **medians over the database**,
///   so that all models share one time grid (unit-area eigenbases: times in units of area).
///   Dividing by the heat trace removes the remaining scale dependence (Sun et al.).
/// - Vocabulary: k-means (`number_of_words`, default 64; k-means++ seeding, `number_of_restarts`
///   restarts, lowest within-cluster dispersion kept) on up to `samples_per_model` (2000)
///   vertices drawn at random (seeded, `random_seed`) from every database model.
/// - Histogram of a model: `h_k = Σ_x A(x) θ_k(x) / Σ_x A(x)`, A(x) the lumped vertex area,
///   with the soft assignment `θ_k(x) ∝ exp(−‖s(x) − w_k‖² / (2σ²))` (normalised over k), σ the
///   median distance of the training samples to their nearest word (label free), or the hard
///   assignment to the nearest word (`soft_assignment(false)`). Histograms sum to 1.
/// - Distance: a `HistogramDistance` (L1 by default, see histogram_distances.h).

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Pointers to the eigenbases of a range of `Laplace_beltrami_eigenbasis` or of pointers to them.
template <class BasisRange>
std::vector<const Laplace_beltrami_eigenbasis*> basis_pointers(const BasisRange& bases)
{
  std::vector<const Laplace_beltrami_eigenbasis*> out;
  for(const auto& b : bases)
  {
    if constexpr(std::is_pointer<std::decay_t<decltype(b)>>::value) out.push_back(b);
    else out.push_back(&b);
  }
  return out;
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofBaselines
/// The vocabulary of a bag of heat kernel signatures, and the histogram of a model.
class Hks_vocabulary
{
public:
  /// The common times t_1..t_m.
  std::vector<double> times;
  /// The words (K × m), one per row.
  internal::Row_matrix words;
  /// The bandwidth σ of the soft assignment.
  double sigma = 1;
  /// Soft (`true`) or hard assignment.
  bool soft = true;

  /// Number of words K.
  std::size_t size() const { return static_cast<std::size_t>(words.rows()); }

  /// The signatures of every vertex of a basis (n × m), see the file documentation, at the
  /// times `time_scale · t_j`.
  Eigen::MatrixXd signatures(const Laplace_beltrami_eigenbasis& basis, double time_scale = 1) const
  {
    std::vector<double> t = times;
    for(double& x : t) x *= time_scale;
    Eigen::MatrixXd s = heat_kernel_signatures(basis, t, true);
    return s.array().max(1e-300).log().matrix();
  }

  /// The histogram of a model (size K, sums to 1), its signatures taken at the times
  /// `time_scale · t_j`.
  Eigen::VectorXd histogram(const Laplace_beltrami_eigenbasis& basis, double time_scale = 1) const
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
};

/// \ingroup PkgCGAL_bofBaselines
/// Builds the HKS vocabulary of a database from the eigenbases of its models (a range of
/// `Laplace_beltrami_eigenbasis`, or of pointers to them).
///
/// \param bases the eigenbases of the database models (unit-area bases, the default of
///        `compute_laplace_beltrami_eigenbasis()`, so that the times are comparable)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `number_of_hks_times` | m | `std::size_t` | `16` |
/// | `number_of_words` | K | `int` | `64` |
/// | `samples_per_model` | training vertices drawn per model | `std::size_t` | `2000` |
/// | `soft_assignment` | soft (Gaussian) or hard histograms | `bool` | `true` |
/// | `number_of_restarts` | k-means restarts | `int` | `3` |
/// | `number_of_iterations` | Lloyd iterations per restart (CGAL's tag) | `int` | `100` |
/// | `random_seed` | seed of the sampling and of k-means (CGAL's tag) | `unsigned int` | `0` |
/// | `number_of_threads` | threads for the restarts (0: all cores); the result does not depend on it | `std::size_t` | `0` |
template <class BasisPointerRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Hks_vocabulary build_hks_vocabulary(const BasisPointerRange& bases, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t m = choose_parameter(get_parameter(np, internal_np::number_of_hks_times), std::size_t(16));
  const int K = choose_parameter(get_parameter(np, internal_np::number_of_words), 64);
  const std::size_t per_model = choose_parameter(get_parameter(np, internal_np::samples_per_model), std::size_t(2000));
  const bool soft = choose_parameter(get_parameter(np, internal_np::soft_assignment), true);
  const int restarts = choose_parameter(get_parameter(np, internal_np::number_of_restarts), 3);
  const int iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 100);
  const std::uint64_t seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const std::size_t threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));

  const std::vector<const Laplace_beltrami_eigenbasis*> ptr = internal::basis_pointers(bases);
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

/// \ingroup PkgCGAL_bofBaselines
/// The time scales of the scale search of `compute_hks_distance_matrix()`: 1, then a geometric
/// sequence up to `range` with a ratio of at most 1.1 (just `{1}` for `range` = 1).
/// \throws Invalid_input if `range` is below 1 or not finite
inline std::vector<double> hks_time_scales(double range)
{
  if(!(range >= 1) || !std::isfinite(range))
    throw Invalid_input("HKS bag of features", "the time-scale range must be a finite number >= 1, got " + std::to_string(range));
  const int steps = static_cast<int>(std::ceil(std::log(range) / std::log(1.1) - 1e-9));
  std::vector<double> s(1, 1.0);
  for(int i = 1; i <= steps; ++i) s.push_back(std::pow(range, double(i) / steps));
  return s;
}

/// \ingroup PkgCGAL_bofBaselines
/// The distance between two models' histograms with a search over the time scale and, optionally,
/// a tolerance for a missing part. The histograms of a model are those of `hks_time_scales()`
/// (a_s: the histogram of model a at the scale s; index 0 of the vector: s = 1); with the
/// tolerance γ (0 by default), `e(x, y) = min_α ‖α x − y‖₁ − γ (1 − α)` over
/// α ∈ {1, 0.95, …, 0.6}, and `d(a, b) = min_s min(e(a_1, b_s), e(b_s, a_1), e(a_s, b_1), e(b_1, a_s))`.
/// Since histograms sum to 1, `‖α a − b‖₁ ≥ 1 − α`: e ≥ 0, and e = (1 − α)(1 − γ) when b is
/// α a plus the histogram of a removed part (a the part, b the whole). γ = 0: the L1 distance
/// (with the scale search). Symmetric.
struct Hks_scale_search_distance
{
  /// The tolerance γ in [0, 1] (0: the L1 distance with the scale search).
  double tolerance = 0;

  /// `e(a, b)`: `a` compared with `b` as possibly a part of it.
  double one_sided(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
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
  /// `min(e(a, b), e(b, a))` (the L1 distance when γ = 0).
  double pair(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
  {
    return tolerance > 0 ? std::min(one_sided(a, b), one_sided(b, a)) : (a - b).lpNorm<1>();
  }
  /// `d(a, b)` of two models given by their histograms at the scales of `hks_time_scales()`.
  /// \throws Invalid_input if a model has no histogram or the sizes differ
  double operator()(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) const
  {
    if(a.empty() || b.empty() || a[0].size() != b[0].size())
      throw Invalid_input("HKS distance", "the two models need histograms of the same size at scale 1");
    double best = pair(a[0], b[0]);
    for(std::size_t s = 1; s < a.size() && s < b.size(); ++s) best = std::min({best, pair(a[0], b[s]), pair(a[s], b[0])});
    return std::max(0.0, best);
  }
};

/// \ingroup PkgCGAL_bofBaselines
/// The N × N HKS bag-of-features distance matrix of models given by their eigenbases.
///
/// Why a time-scale search: the eigenbases are of the unit-area meshes, so a model that lost the
/// fraction f of its area is enlarged by `1/√(1−f)` and its signatures at time t are, away from the
/// cut, those of the complete model at time `(1−f)·t` (the division by the heat trace cancels the
/// amplitude). Comparing `a` at the times `s·t_j` with `b` at `t_j`, for s up to the range, undoes
/// this. With a range of 1 (the default) this is the plain L1 distance of the histograms.
///
/// \param bases the eigenbases (a range of `Laplace_beltrami_eigenbasis` or of pointers to them)
/// \param vocabulary built by `build_hks_vocabulary()`
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `time_scale_range` | largest time scale searched (1: no search) | `double` | `1` |
/// | `partial_tolerance` | γ of `Hks_scale_search_distance` (0: none) | `double` | `0` |
/// | `number_of_threads` | threads (0: all cores); the result does not depend on it | `std::size_t` | `0` |
template <class BasisPointerRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::MatrixXd compute_hks_distance_matrix(const BasisPointerRange& bases, const Hks_vocabulary& vocabulary,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double range = choose_parameter(get_parameter(np, internal_np::time_scale_range), 1.0);
  Hks_scale_search_distance distance;
  distance.tolerance = choose_parameter(get_parameter(np, internal_np::partial_tolerance), 0.0);
  if(!(distance.tolerance >= 0 && distance.tolerance <= 1))
    throw Invalid_input("HKS bag of features", "the partial tolerance must be in [0, 1]");
  const std::size_t threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  const std::vector<double> scales = hks_time_scales(range);
  const std::vector<const Laplace_beltrami_eigenbasis*> ptr = internal::basis_pointers(bases);
  std::vector<std::vector<Eigen::VectorXd>> h(ptr.size());
  internal::parallel_for(ptr.size(), threads, [&](std::size_t i) {
    for(double s : scales) h[i].push_back(vocabulary.histogram(*ptr[i], s));
  });
  return compute_distance_matrix(h, parameters::histogram_distance(distance).number_of_threads(threads));
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BASELINES_HKS_BAG_OF_FEATURES_H
