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

#include <CGAL_bof/config.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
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
  Eigen::MatrixXd signatures(const Laplace_beltrami_eigenbasis& basis, double time_scale = 1) const;

  /// The histogram of a model (size K, sums to 1), its signatures taken at the times
  /// `time_scale · t_j`.
  Eigen::VectorXd histogram(const Laplace_beltrami_eigenbasis& basis, double time_scale = 1) const;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of `build_hks_vocabulary()`.
struct Hks_vocabulary_options
{
  std::size_t number_of_hks_times = 16;
  int number_of_words = 64;
  std::size_t samples_per_model = 2000;
  bool soft_assignment = true;
  int number_of_restarts = 3;
  int number_of_iterations = 100;
  std::uint64_t seed = 0;
  std::size_t number_of_threads = 0;
};

// The body of `build_hks_vocabulary()`.
CGAL_BOF_INLINE Hks_vocabulary build_hks_vocabulary_with_options(const std::vector<const Laplace_beltrami_eigenbasis*>& ptr,
                                                                 const Hks_vocabulary_options& o);

// The named parameters of `compute_hks_distance_matrix()`.
struct Hks_distance_matrix_options
{
  double time_scale_range = 1;
  double partial_tolerance = 0;
  std::size_t number_of_threads = 0;
};

// The body of `compute_hks_distance_matrix()`.
CGAL_BOF_INLINE Eigen::MatrixXd compute_hks_distance_matrix_with_options(const std::vector<const Laplace_beltrami_eigenbasis*>& ptr,
                                                                         const Hks_vocabulary& vocabulary,
                                                                         const Hks_distance_matrix_options& o);

} // namespace internal
/// \endcond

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
  internal::Hks_vocabulary_options o;
  o.number_of_hks_times = choose_parameter(get_parameter(np, internal_np::number_of_hks_times), std::size_t(16));
  o.number_of_words = choose_parameter(get_parameter(np, internal_np::number_of_words), 64);
  o.samples_per_model = choose_parameter(get_parameter(np, internal_np::samples_per_model), std::size_t(2000));
  o.soft_assignment = choose_parameter(get_parameter(np, internal_np::soft_assignment), true);
  o.number_of_restarts = choose_parameter(get_parameter(np, internal_np::number_of_restarts), 3);
  o.number_of_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 100);
  o.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  o.number_of_threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  return internal::build_hks_vocabulary_with_options(internal::basis_pointers(bases), o);
}

/// \ingroup PkgCGAL_bofBaselines
/// The time scales of the scale search of `compute_hks_distance_matrix()`: 1, then a geometric
/// sequence up to `range` with a ratio of at most 1.1 (just `{1}` for `range` = 1).
/// \throws Invalid_input if `range` is below 1 or not finite
CGAL_BOF_INLINE std::vector<double> hks_time_scales(double range);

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
  double one_sided(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  /// `min(e(a, b), e(b, a))` (the L1 distance when γ = 0).
  double pair(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  /// `d(a, b)` of two models given by their histograms at the scales of `hks_time_scales()`.
  /// \throws Invalid_input if a model has no histogram or the sizes differ
  double operator()(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) const;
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
  internal::Hks_distance_matrix_options o;
  o.time_scale_range = choose_parameter(get_parameter(np, internal_np::time_scale_range), 1.0);
  o.partial_tolerance = choose_parameter(get_parameter(np, internal_np::partial_tolerance), 0.0);
  o.number_of_threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  return internal::compute_hks_distance_matrix_with_options(internal::basis_pointers(bases), vocabulary, o);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Baselines/internal/hks_bag_of_features_impl.h>
#endif

#endif // CGAL_BOF_BASELINES_HKS_BAG_OF_FEATURES_H
