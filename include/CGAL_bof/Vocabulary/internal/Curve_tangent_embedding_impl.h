// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_INTERNAL_CURVE_TANGENT_EMBEDDING_IMPL_H
#define CGAL_BOF_VOCABULARY_INTERNAL_CURVE_TANGENT_EMBEDDING_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>

#include <CGAL_bof/Curve_distance/karcher_mean.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/random.h>

#include <algorithm>
#include <mutex>
#include <string>

namespace CGAL_bof {

CGAL_BOF_INLINE void Curve_tangent_embedding::embed(const Closed_curve_3& c, double* out, Elastic_alignment_workspace& ws,
                                                    double* distance_out) const
{
  const Srv_matrix q = srv_of_closed_curve(c);
  if(q.cols() != mean.cols())
    throw Invalid_input("curve", "the curve has " + std::to_string(q.cols()) + " samples, the vocabulary " +
                                     std::to_string(mean.cols()));
  Curve_alignment a;
  if(aligner) aligner.align_to(mean, q, a, ws);
  else distance.align_to(mean, q, a, ws);
  const Srv_matrix v = srv_log_map(mean, a.aligned_srv);
  internal::check_finite(v, "tangent embedding", "an entry of the tangent vector of a curve (coordinate, sample)", "curve");
  for(Eigen::Index j = 0; j < v.cols(); ++j)
    for(int k = 0; k < 3; ++k) out[3 * j + k] = v(k, j);
  if(distance_out) *distance_out = a.distance;
}

CGAL_BOF_INLINE internal::Row_matrix Curve_tangent_embedding::embed_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                             std::size_t threads,
                                                                             const internal::Progress_function& progress,
                                                                             std::vector<double>* distances) const
{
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

namespace internal {

CGAL_BOF_INLINE Curve_tangent_embedding compute_curve_tangent_embedding_of_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                                    const Curve_tangent_embedding_options& o)
{
  if(cs.empty()) throw Invalid_input("vocabulary", "no curve to build a vocabulary from");
  Curve_tangent_embedding e;
  e.distance = o.distance;
  e.aligner = o.aligner;
  const std::size_t sample_size = o.karcher_sample_size;
  const std::uint64_t seed = o.seed;
  const std::size_t threads = resolve_threads(o.number_of_threads);
  const Progress_function& progress = o.progress;

  // Sample (a partial Fisher-Yates shuffle, then sorted so that the order follows the input).
  std::vector<std::size_t> idx(cs.size());
  for(std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const std::size_t m = std::min(sample_size == 0 ? cs.size() : sample_size, cs.size());
  Random rng(Random::derive(seed, 0x6b61726368ULL));
  for(std::size_t i = 0; i < m; ++i) std::swap(idx[i], idx[i + static_cast<std::size_t>(rng.below(cs.size() - i))]);
  idx.resize(m);
  std::sort(idx.begin(), idx.end());
  std::vector<Srv_matrix> sample;
  sample.reserve(m);
  for(std::size_t i : idx) sample.push_back(srv_of_closed_curve(*cs[i], "curve " + std::to_string(i)));
  const Karcher_mean_result km =
      o.aligner ? karcher_mean(sample, parameters::curve_distance(o.aligner).number_of_threads(static_cast<unsigned>(threads)))
                : karcher_mean(sample, parameters::curve_distance(e.distance).number_of_threads(static_cast<unsigned>(threads)));
  e.mean = km.mean;
  e.vectors = e.embed_all(cs, threads, progress, &e.distances_to_mean);
  return e;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_VOCABULARY_INTERNAL_CURVE_TANGENT_EMBEDDING_IMPL_H
