// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_CURVE_TANGENT_EMBEDDING_H
#define CGAL_BOF_VOCABULARY_CURVE_TANGENT_EMBEDDING_H

/// \file Curve_tangent_embedding.h
/// The tangent-space embedding of a collection of closed curves, on which the default vocabulary
/// is built (algorithms.md §3, option B: "tangent-space k-means").
///
/// 1. A global mean shape μ: the Karcher mean (`karcher_mean()`) of a random sample of
///    `karcher_sample_size` curves (default 500; all of them when there are fewer), drawn with
///    `random_seed`. On the 200 SHREC'10 models (≈ 28 000 curves) a mean of all curves would cost
///    20 passes of 28 000 alignments; the sample mean is within the spread of the sample means.
/// 2. Every curve is aligned to μ once (rotation, start point, reparametrisation: the
///    `curve_distance`'s `align_to()`), and mapped to the tangent space at μ by the log map
///    (`srv_log_map()`, with the tangent projection onto T_μ C): v_i ∈ R^{3T}, flattened sample
///    by sample (x, y, z of sample 0, then of sample 1, …). The Euclidean distance between v_i and
///    v_j approximates the elastic distance between the curves (exactly for curves aligned to μ
///    in the same way: a first-order approximation around μ).
/// Deterministic for a seed and independent of the number of threads (each curve is aligned
/// independently; the Karcher mean reduces in input order).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Curve_aligner.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class T>
const Closed_curve_3& curve_ref(const T& c)
{
  if constexpr(std::is_pointer<T>::value) return *c;
  else return c;
}

template <class CurveRange>
std::vector<const Closed_curve_3*> curve_pointers(const CurveRange& curves)
{
  std::vector<const Closed_curve_3*> out;
  for(const auto& c : curves) out.push_back(&curve_ref(c));
  return out;
}

typedef std::function<void(std::size_t, std::size_t)> Progress_function;

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofVocabulary
/// The tangent-space embedding of a set of curves (see the file documentation).
class Curve_tangent_embedding
{
public:
  /// The mean shape μ (an SRV, 3 × T, unit norm, on C).
  Srv_matrix mean;
  /// The curve aligner used for the embedding, unless `aligner` is set.
  Elastic_closed_curve_distance distance;
  /// A user's curve aligner (`curve_distance` given a model of `CurveAligner` other than
  /// `Elastic_closed_curve_distance`); when set it replaces `distance` for the mean shape and
  /// every embedded curve.
  Curve_aligner aligner;
  /// The tangent vectors, one row per curve (N × 3T).
  internal::Row_matrix vectors;
  /// The elastic distance of each curve to μ (radians).
  std::vector<double> distances_to_mean;

  /// Number of samples T of the curves.
  Eigen::Index number_of_samples() const { return mean.cols(); }

  /// The tangent vector at μ of one more curve (3T values), using the caller's workspace.
  void embed(const Closed_curve_3& c, double* out, Elastic_alignment_workspace& ws, double* distance_out = nullptr) const;

  /// The tangent vectors of `curves` (one row each), computed on `threads` threads (0: all
  /// cores); `progress(done, total)` is called from time to time if set.
  template <class CurveRange>
  internal::Row_matrix embed_all(const CurveRange& curves, std::size_t threads = 0,
                                 const internal::Progress_function& progress = internal::Progress_function(),
                                 std::vector<double>* distances = nullptr) const
  {
    return embed_pointers(internal::curve_pointers(curves), threads, progress, distances);
  }

private:
  // The body of `embed_all()`, on pointers to the curves.
  internal::Row_matrix embed_pointers(const std::vector<const Closed_curve_3*>& cs, std::size_t threads,
                                      const internal::Progress_function& progress, std::vector<double>* distances) const;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of `compute_curve_tangent_embedding()`.
struct Curve_tangent_embedding_options
{
  Elastic_closed_curve_distance distance;
  Curve_aligner aligner; // if set, replaces `distance`
  std::size_t karcher_sample_size = 500;
  std::uint64_t seed = 0;
  std::size_t number_of_threads = 0; // as given (0: all cores)
  Progress_function progress;
};

// The body of `compute_curve_tangent_embedding()`, on pointers to the curves.
CGAL_BOF_INLINE Curve_tangent_embedding compute_curve_tangent_embedding_of_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                                    const Curve_tangent_embedding_options& o);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofVocabulary
/// Computes the tangent-space embedding of `curves` (a range of `Closed_curve_3` or of pointers
/// to them; see the file documentation).
///
/// \param curves the curves to embed (all with the same number of samples)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `curve_distance` | the aligner | `Elastic_closed_curve_distance`, or any model of `CurveAligner` (`Curve_aligner.h`) | `Elastic_closed_curve_distance()` (fast mode) |
/// | `karcher_sample_size` | curves in the sample of the Karcher mean | `std::size_t` | `500` |
/// | `random_seed` (CGAL's) | seed of the sample | `unsigned int` | `0` |
/// | `number_of_threads` | threads (0: all cores); the result does not depend on it | `std::size_t` | `0` |
/// | `progress_callback` | called with (done, total) while the curves are aligned | `std::function<void(std::size_t, std::size_t)>` | none |
/// \throws Invalid_input for an empty range or a bad curve
template <class CurveRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Curve_tangent_embedding compute_curve_tangent_embedding(const CurveRange& curves,
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::vector<const Closed_curve_3*> cs = internal::curve_pointers(curves);
  internal::Curve_tangent_embedding_options o;
  const auto distance = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  if constexpr(std::is_same<std::decay_t<decltype(distance)>, Elastic_closed_curve_distance>::value) o.distance = distance;
  else if constexpr(std::is_same<std::decay_t<decltype(distance)>, Curve_aligner>::value) o.aligner = distance;
  else o.aligner = Curve_aligner(distance);
  o.karcher_sample_size = choose_parameter(get_parameter(np, internal_np::karcher_sample_size), std::size_t(500));
  o.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  o.number_of_threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress_function());
  return internal::compute_curve_tangent_embedding_of_pointers(cs, o);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Vocabulary/internal/Curve_tangent_embedding_impl.h>
#endif

#endif // CGAL_BOF_VOCABULARY_CURVE_TANGENT_EMBEDDING_H
