// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_ICC_DISTANCE_H
#define CGAL_BOF_BASELINES_ICC_DISTANCE_H

/// \file icc_distance.h
/// ICC, "indexed closed curves" (El Khoury, Vandeborre, Daoudi 2012, [EVD12] of the seed paper):
/// the comparison method of the paper. Two models are compared level by level, by matching the
/// closed curves that the two models have at the same level (algorithms.md §1.6; the exact rule
/// of EVD12 is not published, this is the reading recommended there).
///
/// **The dissimilarity of two models A and B.** The curves of a model are grouped by their
/// `Closed_curve_3::level` (any integer; levels of A and B are paired by equal value). With
/// `A_ℓ`, `B_ℓ` the curves of level ℓ (n_a and n_b of them) and d a curve distance:
/// - both non-empty, `Icc_curve_matching::NEAREST` (default), the symmetric nearest-curve
///   matching (a chamfer over curves): each curve of A_ℓ is matched to its nearest curve of B_ℓ,
///   and each curve of B_ℓ to its nearest curve of A_ℓ, and the two means are averaged:
///   `d_ℓ = ½ [ mean_{a∈A_ℓ} min_{b∈B_ℓ} d(a,b) + mean_{b∈B_ℓ} min_{a∈A_ℓ} d(a,b) ]`;
/// - both non-empty, `Icc_curve_matching::OPTIMAL_ASSIGNMENT`: a one-to-one matching of minimal
///   total cost (Hungarian method) in which every curve of the smaller side is matched, and each
///   of the |n_a − n_b| curves of the larger side left unmatched pays the penalty p:
///   `d_ℓ = ( min_matching Σ d(a,b) + |n_a − n_b| p ) / max(n_a, n_b)`;
/// - exactly one side empty: `d_ℓ = p`, the `empty_level_penalty` (default π/2, the scale of
///   the elastic distance, whose values lie in [0, π]: about the distance of two unrelated
///   curves). Both rules above give this value when one side is empty (all the curves of the
///   other side are unmatched);
/// - both sides empty: **the level is skipped** (it is neither a match nor a mismatch).
///
/// `D(A, B) = (1/|Λ|) Σ_{ℓ∈Λ} d_ℓ`, Λ the set of levels that occur in A or in B: the mean over
/// the levels that at least one of the two models has. It does not depend on the number of
/// levels L of the extraction, nor on levels that neither model has. Two models without any
/// curve are at distance 0. D ≥ 0, D(A, A) = 0 when d(a, a) = 0 (the elastic distance of a
/// curve to itself is 0 up to the accuracy of the alignment), and D is symmetric when d is:
/// exactly for `NEAREST` (the same floating-point operations in both orders), up to rounding for
/// `OPTIMAL_ASSIGNMENT` when n_a = n_b (the assignment is solved on the matrix or on its
/// transpose).
///
/// **All pairs of a collection** (`compute_icc_distance_matrix()`). The exact ICC of N models
/// costs `N²/2 · Σ_ℓ n_a n_b` curve distances: with the elastic distance (about 1 ms a pair) and
/// 50–150 curves a model, hours for the 200 SHREC'10 models. Two modes (`icc_distance_mode`):
/// - `Icc_distance_mode::TANGENT_APPROXIMATION` (**the default**): every curve is aligned once to
///   a global mean shape μ and mapped to the tangent space at μ (`Curve_tangent_embedding`,
///   the embedding of the default vocabulary); the curve distance is then approximated by the
///   Euclidean distance of the tangent vectors, `d(a, b) ≈ ‖v_a − v_b‖ / √T` (radians: the
///   vectors hold the 3T SRV coordinates, whose L² norm has the factor 1/T; exact to first
///   order around μ). Cost: one alignment per curve, then 3T flops per curve pair. A tangent
///   embedding computed earlier for the same curves (e.g. for the vocabulary) can be passed in
///   (`tangent_embedding`).
/// - `Icc_distance_mode::EXACT`: the curve distance itself for every pair (for small
///   collections, and for curve distances that have no tangent embedding: the tangent mode needs
///   `Elastic_closed_curve_distance`, so `EXACT` is the default for any other curve distance).
/// The matrix is symmetric (each unordered pair is evaluated once), its diagonal is 0, rows and
/// columns follow the order of the models, and it is identical for any number of threads and
/// deterministic for a `random_seed` (which only chooses the sample of the Karcher mean).
///
/// **Measured** on `shrec10_subset25` (25 models, about 2 500 curves, 2 threads; `bof_benchmark`):
/// the tangent mode costs the embedding (27 s, shared with the bag of closed curves) plus 0.02 s
/// of matching; the exact mode 372 s (`NEAREST`) and 526 s (`OPTIMAL_ASSIGNMENT`). Over the model
/// pairs the two modes are rank-correlated (Spearman 0.99 on 7 of the models), and with
/// `OPTIMAL_ASSIGNMENT` they retrieve alike (paper convention NN/FT 0.96/0.928 tangent,
/// 0.96/0.936 exact); with `NEAREST`, whose model distances differ little from one model to the
/// next, the approximation changes the nearest neighbours (NN/FT 0.32/0.496 tangent, 0.60/0.592
/// exact). A tangent space per level (a mean shape per level; tried, not kept) measured hardly
/// better (0.36/0.520) at four times the cost. `OPTIMAL_ASSIGNMENT` retrieves much better than `NEAREST` because the
/// unmatched curves make the number of curves of a level count, which the nearest-curve matching
/// ignores.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <string>
#include <type_traits>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBaselines
/// How the curves of one level of two models are matched by ICC (see the file documentation).
enum class Icc_curve_matching
{
  NEAREST,           ///< symmetric nearest-curve matching (default)
  OPTIMAL_ASSIGNMENT ///< one-to-one min-cost assignment, unmatched curves pay the penalty
};

/// \ingroup PkgCGAL_bofBaselines
/// How `compute_icc_distance_matrix()` evaluates the curve distances (see the file documentation).
enum class Icc_distance_mode
{
  TANGENT_APPROXIMATION, ///< Euclidean distance of the tangent vectors at a global mean shape (default)
  EXACT                  ///< the curve distance itself for every pair of curves
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The minimal total cost of a one-to-one assignment in the n × m matrix C (finite entries):
// every row gets a distinct column when n ≤ m, every column a distinct row when n > m (solved on
// the transpose, so that C and Cᵀ give bit-identical results). Hungarian method in its
// shortest-augmenting-path form: rows are inserted one at a time; dual potentials u (rows) and
// v (columns) keep every reduced cost C(i,j) − u_i − v_j ≥ 0 and 0 on the matched pairs; a
// Dijkstra-like search over reduced costs finds the cheapest alternating path from the new row
// to a free column, the potentials are raised along the search tree, and the matching is
// flipped along the path. O(n² m). `match` (optional) receives for each row its column (or −1).
CGAL_BOF_INLINE double min_cost_assignment(const Eigen::MatrixXd& C, std::vector<int>* match = nullptr);

// d_ℓ for a level where both models have curves; C(i, j) = d(a_i, b_j) (see the file documentation).
CGAL_BOF_INLINE double icc_level_dissimilarity(const Eigen::MatrixXd& C, Icc_curve_matching matching, double penalty);

// The curves of one model grouped by level: `levels` sorted and distinct, the curves of
// levels[k] are curves[offsets[k] .. offsets[k+1]) (indices given by the caller, input order
// kept within a level).
struct Icc_model_levels
{
  std::vector<int> levels;
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> curves;
};

// Groups curves (their levels, and the index each one is known by) by level.
CGAL_BOF_INLINE Icc_model_levels group_curves_by_level(const std::vector<int>& level_of_curve, std::size_t first_index);

// D(A, B) with cost(i, j) the curve distance between the curves known by indices i (of A) and j
// (of B). Levels are visited in increasing order, so that D(A, B) and D(B, A) perform the same
// operations when the cost is symmetric.
template <class Cost>
double icc_model_dissimilarity(const Icc_model_levels& A, const Icc_model_levels& B, const Cost& cost,
                               Icc_curve_matching matching, double penalty)
{
  double sum = 0;
  std::size_t count = 0, i = 0, j = 0;
  Eigen::MatrixXd C;
  while(i < A.levels.size() || j < B.levels.size())
  {
    ++count;
    if(j == B.levels.size() || (i < A.levels.size() && A.levels[i] < B.levels[j]))
    {
      sum += penalty; // only A has this level
      ++i;
      continue;
    }
    if(i == A.levels.size() || B.levels[j] < A.levels[i])
    {
      sum += penalty; // only B has this level
      ++j;
      continue;
    }
    const std::size_t a0 = A.offsets[i], na = A.offsets[i + 1] - a0, b0 = B.offsets[j], nb = B.offsets[j + 1] - b0;
    C.resize(Eigen::Index(na), Eigen::Index(nb));
    for(std::size_t r = 0; r < na; ++r)
      for(std::size_t c = 0; c < nb; ++c) C(Eigen::Index(r), Eigen::Index(c)) = cost(A.curves[a0 + r], B.curves[b0 + c]);
    // The assignment needs finite costs (a NaN stalls its search), the nearest matching would skip a NaN.
    check_finite(C, "ICC", "a curve distance of a level (curve of A, curve of B)");
    sum += icc_level_dissimilarity(C, matching, penalty);
    ++i;
    ++j;
  }
  return count == 0 ? 0.0 : sum / double(count);
}

CGAL_BOF_INLINE void check_icc_penalty(double penalty);

template <class Distance>
struct Is_elastic_curve_distance : std::is_same<std::decay_t<Distance>, Elastic_closed_curve_distance>
{};

// The curve distance between curves given by index, exact: with the elastic distance on SRVs
// computed once per curve, otherwise with the distance's operator() on the curves.
template <class CurveDistance>
class Icc_exact_costs
{
public:
  Icc_exact_costs(const CurveDistance& d, const std::vector<const Closed_curve_3*>& curves) : m_distance(d), m_curves(curves)
  {
    if constexpr(Is_elastic_curve_distance<CurveDistance>::value)
    {
      m_srvs.reserve(curves.size());
      for(std::size_t i = 0; i < curves.size(); ++i) m_srvs.push_back(srv_of_closed_curve(*curves[i], "curve " + std::to_string(i)));
    }
  }

  // A functor for one thread (it owns the alignment buffers).
  struct Cost
  {
    const Icc_exact_costs* owner;
    mutable Elastic_alignment_workspace ws;
    double operator()(std::size_t i, std::size_t j) const
    {
      if constexpr(Is_elastic_curve_distance<CurveDistance>::value)
        return owner->m_distance.distance(owner->m_srvs[i], owner->m_srvs[j], ws);
      else
        return static_cast<double>(owner->m_distance(*owner->m_curves[i], *owner->m_curves[j]));
    }
  };
  Cost cost() const { return Cost{this, Elastic_alignment_workspace()}; }

private:
  const CurveDistance& m_distance;
  const std::vector<const Closed_curve_3*>& m_curves;
  std::vector<Srv_matrix> m_srvs;
};

template <class CurveRange>
std::vector<int> levels_of(const CurveRange& curves)
{
  std::vector<int> l;
  for(const auto& c : curves) l.push_back(curve_ref(c).level);
  return l;
}

// The N x N matrix of D(A, B) over the models; `make_cost()` makes the cost functor of one pair.
template <class MakeCost>
Eigen::MatrixXd icc_matrix_of(const std::vector<Icc_model_levels>& models, const MakeCost& make_cost,
                              Icc_curve_matching matching, double penalty, std::size_t threads,
                              const Progress_function& progress)
{
  auto row_progress = [&progress](std::size_t done, std::size_t total) {
    if(progress) progress(done, total);
  };
  return compute_distance_matrix(
      models, parameters::histogram_distance([&](const Icc_model_levels& A, const Icc_model_levels& B) {
                return icc_model_dissimilarity(A, B, make_cost(), matching, penalty);
              })
                  .number_of_threads(threads)
                  .progress_callback(row_progress));
}

// The named parameters of `compute_icc_distance_matrix()` (but the curve distance).
struct Icc_matrix_options
{
  Icc_distance_mode mode = Icc_distance_mode::TANGENT_APPROXIMATION;
  Icc_curve_matching matching = Icc_curve_matching::NEAREST;
  double penalty = 0;
  const Curve_tangent_embedding* tangent_embedding = nullptr;
  std::size_t karcher_sample_size = 500;
  unsigned seed = 0;
  std::size_t number_of_threads = 0;
  Progress_function progress;
};

// The body of `compute_icc_distance_matrix()` with `Elastic_closed_curve_distance` (both modes), on
// all the curves (model by model) and the models' levels.
CGAL_BOF_INLINE Eigen::MatrixXd elastic_icc_distance_matrix(const Elastic_closed_curve_distance& d,
                                                            const std::vector<const Closed_curve_3*>& all,
                                                            const std::vector<Icc_model_levels>& models,
                                                            const Icc_matrix_options& o);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofBaselines
/// The ICC dissimilarity of two models from their closed curves (see the file documentation),
/// with the exact curve distance.
///
/// \tparam CurveDistance a model of `CurveDistance` (`double operator()(const Closed_curve_3&,
///         const Closed_curve_3&) const`, symmetric, ≥ 0); with `Elastic_closed_curve_distance`
///         the SRV of each curve is computed once per call.
template <class CurveDistance = Elastic_closed_curve_distance>
class Icc_distance
{
public:
  /// The type of the distance.
  typedef double FT;

  /// ICC with the curve distance `d`, the matching rule and the penalty of a level that only
  /// one model has.
  /// \throws Invalid_input if the penalty is negative or not finite
  explicit Icc_distance(const CurveDistance& d = CurveDistance(), Icc_curve_matching matching = Icc_curve_matching::NEAREST,
                        double empty_level_penalty = default_empty_level_penalty())
    : m_distance(d), m_matching(matching), m_penalty(empty_level_penalty)
  {
    internal::check_icc_penalty(m_penalty);
  }

  /// π/2.
  static double default_empty_level_penalty() { return 1.57079632679489661923; }

  /// The curve distance.
  const CurveDistance& curve_distance() const { return m_distance; }
  /// The matching rule.
  Icc_curve_matching curve_matching() const { return m_matching; }
  /// The penalty of a level that only one model has.
  double empty_level_penalty() const { return m_penalty; }

  /// D(A, B) for the curves of two models (ranges of `Closed_curve_3`, or of pointers to them).
  /// \throws Invalid_input for a bad curve (see the curve distance)
  template <class CurveRangeA, class CurveRangeB>
  double operator()(const CurveRangeA& a, const CurveRangeB& b) const
  {
    std::vector<const Closed_curve_3*> all = internal::curve_pointers(a);
    const std::size_t na = all.size();
    for(const auto& c : b) all.push_back(&internal::curve_ref(c));
    const internal::Icc_model_levels A = internal::group_curves_by_level(internal::levels_of(a), 0);
    const internal::Icc_model_levels B = internal::group_curves_by_level(internal::levels_of(b), na);
    const internal::Icc_exact_costs<CurveDistance> costs(m_distance, all);
    return internal::icc_model_dissimilarity(A, B, costs.cost(), m_matching, m_penalty);
  }

private:
  CurveDistance m_distance;
  Icc_curve_matching m_matching;
  double m_penalty;
};

/// \ingroup PkgCGAL_bofBaselines
/// The ICC dissimilarity D(A, B) of two models from their closed curves, with the exact curve
/// distance (see the file documentation).
///
/// \param a the curves of model A (a range of `Closed_curve_3`, or of pointers to them)
/// \param b the curves of model B (idem)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `curve_distance` | the curve distance d | a model of `CurveDistance` | `Elastic_closed_curve_distance()` |
/// | `curve_matching` | matching of the curves of a level | `Icc_curve_matching` | `NEAREST` |
/// | `empty_level_penalty` | d_ℓ of a level that only one model has | `double` | `π/2` |
/// \throws Invalid_input for a negative or non-finite penalty, or a bad curve
template <class CurveRangeA, class CurveRangeB, class NamedParameters = CGAL::parameters::Default_named_parameters>
double compute_icc_distance(const CurveRangeA& a, const CurveRangeB& b,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto d = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  typedef std::decay_t<decltype(d)> Curve_distance;
  const Icc_curve_matching matching =
      choose_parameter(get_parameter(np, internal_np::curve_matching), Icc_curve_matching::NEAREST);
  const double penalty = choose_parameter(get_parameter(np, internal_np::empty_level_penalty),
                                          Icc_distance<Curve_distance>::default_empty_level_penalty());
  return Icc_distance<Curve_distance>(d, matching, penalty)(a, b);
}

/// \ingroup PkgCGAL_bofBaselines
/// The N × N ICC distance matrix of a collection. Symmetric, zero diagonal, rows and columns in
/// the order of the models, identical for any number of threads.
/// **By default the curve distances are approximated in the tangent space at a global mean
/// shape** (`Icc_distance_mode::TANGENT_APPROXIMATION`); `icc_distance_mode(Icc_distance_mode::EXACT)`
/// evaluates the curve distance itself for every pair (see the file documentation for the cost).
///
/// \param curves_per_model `curves_per_model[i]` holds the closed curves of model i (a range of
///        ranges of `Closed_curve_3`, or of pointers to them)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `icc_distance_mode` | tangent approximation or exact curve distances | `Icc_distance_mode` | `TANGENT_APPROXIMATION` with `Elastic_closed_curve_distance`, `EXACT` with any other curve distance |
/// | `curve_distance` | the curve distance (`EXACT`), or the aligner of the tangent embedding | a model of `CurveDistance` (`Elastic_closed_curve_distance` for the tangent mode) | `Elastic_closed_curve_distance()` |
/// | `curve_matching` | matching of the curves of a level | `Icc_curve_matching` | `NEAREST` |
/// | `empty_level_penalty` | d_ℓ of a level that only one model has | `double` | `π/2` |
/// | `tangent_embedding` | a tangent embedding of the same curves, in the order model 0's curves, then model 1's, … (as `compute_bof_distance_matrix()` builds it), used instead of computing one (tangent mode) | `const Curve_tangent_embedding*` | none |
/// | `karcher_sample_size` | curves in the sample of the global mean (tangent mode, when no embedding is given) | `std::size_t` | `500` |
/// | `random_seed` (CGAL's) | seed of that sample | `unsigned int` | `0` |
/// | `number_of_threads` | threads (0: all cores); the result does not depend on it | `std::size_t` | `0` |
/// | `progress_callback` | called with (done, total): curves aligned to the mean (tangent mode, when the embedding is computed here), then rows of the matrix done | `std::function<void(std::size_t, std::size_t)>` | none |
/// \throws Invalid_input for a negative or non-finite penalty, a bad curve, a tangent embedding
///         whose size does not match the curves, or the tangent mode with a curve distance other
///         than `Elastic_closed_curve_distance`
template <class ModelRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::MatrixXd compute_icc_distance_matrix(const ModelRange& curves_per_model,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto d = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  typedef std::decay_t<decltype(d)> Curve_distance;
  constexpr bool elastic = internal::Is_elastic_curve_distance<Curve_distance>::value;
  const Icc_distance_mode mode = choose_parameter(get_parameter(np, internal_np::icc_distance_mode),
                                                  elastic ? Icc_distance_mode::TANGENT_APPROXIMATION : Icc_distance_mode::EXACT);
  const Icc_curve_matching matching =
      choose_parameter(get_parameter(np, internal_np::curve_matching), Icc_curve_matching::NEAREST);
  const double penalty = choose_parameter(get_parameter(np, internal_np::empty_level_penalty),
                                          Icc_distance<Curve_distance>::default_empty_level_penalty());
  internal::check_icc_penalty(penalty);
  const Curve_tangent_embedding* given =
      choose_parameter(get_parameter(np, internal_np::tangent_embedding), static_cast<const Curve_tangent_embedding*>(nullptr));
  const std::size_t sample_size = choose_parameter(get_parameter(np, internal_np::karcher_sample_size), std::size_t(500));
  const unsigned seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const std::size_t threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  const internal::Progress_function progress =
      choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress_function());

  // All curves, model by model, and each model's levels with global curve indices.
  std::vector<const Closed_curve_3*> all;
  std::vector<internal::Icc_model_levels> models;
  for(const auto& m : curves_per_model)
  {
    const std::size_t first = all.size();
    for(const auto& c : m) all.push_back(&internal::curve_ref(c));
    models.push_back(internal::group_curves_by_level(internal::levels_of(m), first));
  }

  if constexpr(elastic)
  {
    internal::Icc_matrix_options o;
    o.mode = mode;
    o.matching = matching;
    o.penalty = penalty;
    o.tangent_embedding = given;
    o.karcher_sample_size = sample_size;
    o.seed = seed;
    o.number_of_threads = threads;
    o.progress = progress;
    return internal::elastic_icc_distance_matrix(d, all, models, o);
  }
  else
  {
    if(mode == Icc_distance_mode::EXACT)
    {
      const internal::Icc_exact_costs<Curve_distance> costs(d, all);
      return internal::icc_matrix_of(models, [&costs]() { return costs.cost(); }, matching, penalty, threads, progress);
    }
    throw Invalid_input("ICC", "the tangent approximation needs Elastic_closed_curve_distance as the curve distance; "
                               "use icc_distance_mode(Icc_distance_mode::EXACT) with another curve distance");
  }
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Baselines/internal/icc_distance_impl.h>
#endif

#endif // CGAL_BOF_BASELINES_ICC_DISTANCE_H
