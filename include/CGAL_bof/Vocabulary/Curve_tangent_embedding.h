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

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Curve_distance/karcher_mean.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <algorithm>
#include <functional>
#include <mutex>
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
  /// The curve aligner used for the embedding.
  Elastic_closed_curve_distance distance;
  /// The tangent vectors, one row per curve (N × 3T).
  internal::Row_matrix vectors;
  /// The elastic distance of each curve to μ (radians).
  std::vector<double> distances_to_mean;

  /// Number of samples T of the curves.
  Eigen::Index number_of_samples() const { return mean.cols(); }

  /// The tangent vector at μ of one more curve (3T values), using the caller's workspace.
  void embed(const Closed_curve_3& c, double* out, Elastic_alignment_workspace& ws, double* distance_out = nullptr) const
  {
    const Srv_matrix q = srv_of_closed_curve(c);
    if(q.cols() != mean.cols())
      throw Invalid_input("curve", "the curve has " + std::to_string(q.cols()) + " samples, the vocabulary " +
                                       std::to_string(mean.cols()));
    Curve_alignment a;
    distance.align_to(mean, q, a, ws);
    const Srv_matrix v = srv_log_map(mean, a.aligned_srv);
    internal::check_finite(v, "tangent embedding", "an entry of the tangent vector of a curve (coordinate, sample)", "curve");
    for(Eigen::Index j = 0; j < v.cols(); ++j)
      for(int k = 0; k < 3; ++k) out[3 * j + k] = v(k, j);
    if(distance_out) *distance_out = a.distance;
  }

  /// The tangent vectors of `curves` (one row each), computed on `threads` threads (0: all
  /// cores); `progress(done, total)` is called from time to time if set.
  template <class CurveRange>
  internal::Row_matrix embed_all(const CurveRange& curves, std::size_t threads = 0,
                                 const internal::Progress_function& progress = internal::Progress_function(),
                                 std::vector<double>* distances = nullptr) const
  {
    const std::vector<const Closed_curve_3*> cs = internal::curve_pointers(curves);
    internal::Row_matrix V(static_cast<Eigen::Index>(cs.size()), 3 * mean.cols());
    if(distances) distances->assign(cs.size(), 0.0);
    std::mutex mutex;
    std::size_t done = 0;
    internal::parallel_chunks(cs.size(), threads, [&](std::size_t begin, std::size_t end) {
      Elastic_alignment_workspace ws;
      for(std::size_t i = begin; i < end; ++i)
      {
        embed(*cs[i], V.data() + static_cast<Eigen::Index>(i) * V.cols(), ws, distances ? &(*distances)[i] : nullptr);
        if(!progress) continue;
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if(done % 256 == 0 || done == cs.size()) progress(done, cs.size());
      }
    });
    return V;
  }
};

/// \ingroup PkgCGAL_bofVocabulary
/// Computes the tangent-space embedding of `curves` (a range of `Closed_curve_3` or of pointers
/// to them; see the file documentation).
///
/// \param curves the curves to embed (all with the same number of samples)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `curve_distance` | the aligner | `Elastic_closed_curve_distance` | `Elastic_closed_curve_distance()` (fast mode) |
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
  if(cs.empty()) throw Invalid_input("vocabulary", "no curve to build a vocabulary from");
  Curve_tangent_embedding e;
  e.distance = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  const std::size_t sample_size = choose_parameter(get_parameter(np, internal_np::karcher_sample_size), std::size_t(500));
  const std::uint64_t seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const std::size_t threads = internal::resolve_threads(choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0)));
  const internal::Progress_function progress =
      choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress_function());

  // Sample (a partial Fisher-Yates shuffle, then sorted so that the order follows the input).
  std::vector<std::size_t> idx(cs.size());
  for(std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const std::size_t m = std::min(sample_size == 0 ? cs.size() : sample_size, cs.size());
  internal::Random rng(internal::Random::derive(seed, 0x6b61726368ULL));
  for(std::size_t i = 0; i < m; ++i) std::swap(idx[i], idx[i + static_cast<std::size_t>(rng.below(cs.size() - i))]);
  idx.resize(m);
  std::sort(idx.begin(), idx.end());
  std::vector<Srv_matrix> sample;
  sample.reserve(m);
  for(std::size_t i : idx) sample.push_back(srv_of_closed_curve(*cs[i], "curve " + std::to_string(i)));
  const Karcher_mean_result km =
      karcher_mean(sample, parameters::curve_distance(e.distance).number_of_threads(static_cast<unsigned>(threads)));
  e.mean = km.mean;
  e.vectors = e.embed_all(cs, threads, progress, &e.distances_to_mean);
  return e;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_VOCABULARY_CURVE_TANGENT_EMBEDDING_H
