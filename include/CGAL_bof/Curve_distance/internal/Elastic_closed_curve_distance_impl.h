// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_ELASTIC_CLOSED_CURVE_DISTANCE_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_ELASTIC_CLOSED_CURVE_DISTANCE_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>

namespace CGAL_bof {

CGAL_BOF_INLINE Srv_matrix apply_alignment(const Srv_matrix& x2, const Curve_alignment& a)
{
  Srv_matrix w;
  warp_closed_curve(x2, a.start, a.gamma, w, a.interpolation);
  w = a.rotation * w;
  const Eigen::Vector3d mean = w.rowwise().mean();
  w.colwise() -= mean;
  return w;
}

CGAL_BOF_INLINE double Elastic_closed_curve_distance::operator()(const Closed_curve_3& a, const Closed_curve_3& b) const
{
  const Srv_matrix qa = srv_of_closed_curve(a, "first curve"), qb = srv_of_closed_curve(b, "second curve");
  check_same_size(qa, qb, "curves");
  return (*this)(qa, qb);
}

CGAL_BOF_INLINE double Elastic_closed_curve_distance::operator()(const Srv_matrix& qa, const Srv_matrix& qb) const
{
  Elastic_alignment_workspace ws;
  return distance(qa, qb, ws);
}

CGAL_BOF_INLINE double Elastic_closed_curve_distance::distance(const Srv_matrix& qa, const Srv_matrix& qb, Elastic_alignment_workspace& ws) const
{
  Curve_alignment& a = ws.result;
  if(m_options.symmetrization == Curve_distance_symmetrization::MINIMUM)
  {
    align_to(qa, qb, a, ws);
    const double d = a.distance;
    align_to(qb, qa, a, ws);
    return std::min(d, a.distance);
  }
  if(std::lexicographical_compare(qb.data(), qb.data() + qb.size(), qa.data(), qa.data() + qa.size()))
    align_to(qb, qa, a, ws);
  else
    align_to(qa, qb, a, ws);
  return a.distance;
}

CGAL_BOF_INLINE Curve_alignment Elastic_closed_curve_distance::align(const Closed_curve_3& target, const Closed_curve_3& moving) const
{
  const Srv_matrix qt = srv_of_closed_curve(target, "target curve"), qm = srv_of_closed_curve(moving, "moving curve");
  check_same_size(qt, qm, "curves");
  return align_to(qt, qm);
}

CGAL_BOF_INLINE Curve_alignment Elastic_closed_curve_distance::align_to(const Srv_matrix& target_q, const Srv_matrix& q) const
{
  Elastic_alignment_workspace ws;
  Curve_alignment a;
  align_to(target_q, q, a, ws);
  return a;
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::align_to(const Srv_matrix& target_q, const Srv_matrix& q, Curve_alignment& out,
              Elastic_alignment_workspace& ws) const
{
  check_srv_pair(target_q, q);
  const Eigen::Index T = q.cols();
  const int t = int(T);
  prepare(target_q, ws.q1);
  prepare(q, ws.q2);
  ws.polygon.set_cubic(m_options.warp_interpolation == Warp_interpolation::CUBIC);
  ws.polygon.assign_srv(ws.q2);

  // 1. Seed candidates.
  ws.candidates.clear();
  if(m_options.seed_search == Seed_search::EXHAUSTIVE)
    for(int k = 0; k < t; k += 4) ws.candidates.push_back(k);
  else
    fast_candidates(ws);

  // 2.-4. Evaluate the candidates, keep the best.
  const bool polish_each = m_options.seed_search == Seed_search::FAST && m_options.polish_every_candidate;
  double best = -2;
  int best_k = 0;
  Eigen::Matrix3d best_R = Eigen::Matrix3d::Identity();
  for(int k : ws.candidates)
  {
    Eigen::Matrix3d R;
    const double v = evaluate_candidate(k, polish_each, R, ws);
    if(v > best + 1e-14) // ties (rounding) keep the earlier, better-ranked candidate
    {
      best = v;
      best_k = k;
      best_R = R;
      ws.best_g = ws.g;
      ws.best_aligned = ws.aligned;
    }
  }
  if(best == -2) // v > best is false for a NaN only
    throw Numerical_error("elastic distance: the inner product of every seed candidate is NaN");
  if(!polish_each && m_options.use_reparametrization && m_options.warp_refinement_iterations > 0)
  {
    internal::refine_warp(ws.q1, ws.polygon, ws.best_g, best_R, m_options.allow_reflection,
                          m_options.warp_refinement_iterations, ws.refine, ws.best_aligned);
    finish(ws.best_aligned);
  }

  out.aligned_srv = ws.best_aligned;
  out.inner_product = std::max(-1.0, std::min(1.0, srv_inner_product(ws.q1, out.aligned_srv)));
  out.distance = srv_angle(ws.q1, out.aligned_srv);
  out.rotation = best_R;
  out.interpolation = m_options.warp_interpolation;
  out.shift = best_k;
  const double g0 = ws.best_g.front();
  out.start = g0 / double(T) - std::floor(g0 / double(T));
  out.gamma.resize(std::size_t(T) + 1);
  for(std::size_t j = 0; j <= std::size_t(T); ++j) out.gamma[j] = (ws.best_g[j] - g0) / double(T);
  out.gamma.front() = 0;
  out.gamma.back() = 1;
  internal::check_finite(out.distance, "elastic distance", "the distance", "srv");
  internal::check_finite(out.aligned_srv, "elastic distance", "an entry of the aligned SRV (coordinate, sample)", "srv");
  internal::check_finite(out.gamma.begin(), out.gamma.end(), "elastic distance", "the reparametrization", "srv");
  internal::check_finite(out.start, "elastic distance", "the start point", "srv");
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::init()
{
  const int nb = m_options.effective_dp_neighborhood();
  if(nb < 1 || nb > 20)
    throw Invalid_input("Elastic_closed_curve_distance", "dp_neighborhood must be in [1, 20] (got " +
                                                             std::to_string(nb) + ")");
  if(m_options.number_of_seed_candidates < 1)
    throw Invalid_input("Elastic_closed_curve_distance", "number_of_seed_candidates must be at least 1");
  m_steps = internal::Dp_steps(nb);
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::check_same_size(const Srv_matrix& a, const Srv_matrix& b, const std::string& source)
{
  if(a.cols() != b.cols())
    throw Invalid_input(source, "the two curves have different numbers of samples (" + std::to_string(a.cols()) +
                                    " and " + std::to_string(b.cols()) + "); resample them to the same T");
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::check_srv_pair(const Srv_matrix& a, const Srv_matrix& b)
{
  if(a.cols() < 4 || b.cols() < 4)
    throw Invalid_input("srv", "a closed curve needs at least 4 samples (got " + std::to_string(std::min(a.cols(), b.cols())) + ")");
  check_same_size(a, b, "srv");
  if(!a.allFinite() || !b.allFinite()) throw Invalid_input("srv", "the SRV has non-finite entries");
  if(a.squaredNorm() == 0 || b.squaredNorm() == 0) throw Invalid_input("srv", "the SRV is zero (a curve of zero length)");
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::prepare(const Srv_matrix& in, Srv_matrix& out) const
{
  out = in;
  internal::check_finite(normalize_srv(out), "elastic distance",
                         "the norm of an input SRV (entries too large for double precision)", "srv");
  if(m_options.use_closure_projection && srv_closure_residual(out) > m_options.closure_tolerance)
    project_to_closed_srv(out, m_options.closure_tolerance, m_options.closure_max_iterations);
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::finish(Srv_matrix& q) const
{
  if(m_options.use_closure_projection && srv_closure_residual(q) > m_options.closure_tolerance)
    project_to_closed_srv(q, m_options.closure_tolerance, m_options.closure_max_iterations);
}

CGAL_BOF_INLINE void Elastic_closed_curve_distance::fast_candidates(Elastic_alignment_workspace& ws) const
{
  internal::scan_circular_shifts(ws.q1, ws.q2, m_options.allow_reflection, ws.scan, ws.scores);
  const int T = int(ws.scores.size());
  const auto& s = ws.scores;
  std::vector<std::pair<double, int>>& maxima = ws.maxima;
  std::vector<std::pair<double, int>>& others = ws.others;
  maxima.clear();
  others.clear();
  for(int k = 0; k < T; ++k)
  {
    const double prev = s[std::size_t((k + T - 1) % T)], next = s[std::size_t((k + 1) % T)];
    if(s[std::size_t(k)] > prev && s[std::size_t(k)] >= next)
      maxima.emplace_back(-s[std::size_t(k)], k);
    else
      others.emplace_back(-s[std::size_t(k)], k);
  }
  std::sort(maxima.begin(), maxima.end());
  std::sort(others.begin(), others.end());
  const std::size_t wanted = m_options.use_reparametrization ? std::size_t(m_options.number_of_seed_candidates) : 1;
  for(std::size_t i = 0; i < maxima.size() && ws.candidates.size() < wanted; ++i)
    ws.candidates.push_back(maxima[i].second);
  for(std::size_t i = 0; i < others.size() && ws.candidates.size() < wanted; ++i)
    ws.candidates.push_back(others[i].second);
  // The basins next to the best seed: the rotation-only score often ranks the right seed of
  // dissimilar curves a few samples away from its maximum.
  if(m_options.use_reparametrization && !ws.candidates.empty())
  {
    const int best = ws.candidates.front(), delta = std::max(1, (T + 16) / 32);
    for(int off : {-delta, delta})
    {
      const int k = ((best + off) % T + T) % T;
      if(std::find(ws.candidates.begin(), ws.candidates.end(), k) == ws.candidates.end()) ws.candidates.push_back(k);
    }
  }
}

CGAL_BOF_INLINE double Elastic_closed_curve_distance::evaluate_candidate(int k, bool polish, Eigen::Matrix3d& R, Elastic_alignment_workspace& ws) const
{
  const Eigen::Index T = ws.q1.cols();
  const int t = int(T);
  circular_shift(ws.q2, k, ws.shifted);
  R = internal::best_rotation(ws.q1 * ws.shifted.transpose(), m_options.allow_reflection);
  ws.g.resize(std::size_t(T) + 1);
  if(!m_options.use_reparametrization)
  {
    for(int j = 0; j <= t; ++j) ws.g[std::size_t(j)] = double(k + j);
    ws.aligned = R * ws.shifted;
    finish(ws.aligned);
    return srv_inner_product(ws.q1, ws.aligned);
  }
  ws.rotated = R * ws.shifted;
  const int band = int(std::ceil(m_options.effective_dp_band_width() * double(T)));
  const bool identity = (ws.q1 - ws.rotated).squaredNorm() / double(T) <= 1e-8; // ‖q1 − R q2‖ ≤ 1e-4
  for(int round = 0; round <= m_options.alignment_refinements; ++round)
  {
    if(identity)
    {
      ws.gamma.resize(std::size_t(T) + 1);
      for(int j = 0; j <= t; ++j) ws.gamma[std::size_t(j)] = double(j) / double(T);
      break;
    }
    ws.P.resize(std::size_t(T) * std::size_t(T));
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(ws.P.data(), T, T).noalias() =
        ws.q1.transpose() * ws.rotated;
    internal::dp_reparametrization(ws.P.data(), t, m_steps, band, ws.dp, ws.gamma);
    for(int j = 0; j <= t; ++j) ws.g[std::size_t(j)] = double(k) + double(T) * ws.gamma[std::size_t(j)];
    if(round < m_options.alignment_refinements)
    {
      internal::warped_srv(ws.polygon, ws.g, ws.y, ws.warped);
      R = internal::best_rotation(ws.q1 * ws.warped.transpose(), m_options.allow_reflection);
      ws.rotated = R * ws.shifted;
    }
  }
  for(int j = 0; j <= t; ++j) ws.g[std::size_t(j)] = double(k) + double(T) * ws.gamma[std::size_t(j)];
  if(polish && m_options.warp_refinement_iterations > 0)
  {
    internal::refine_warp(ws.q1, ws.polygon, ws.g, R, m_options.allow_reflection,
                          m_options.warp_refinement_iterations, ws.refine, ws.aligned);
  }
  else
  {
    internal::warped_srv(ws.polygon, ws.g, ws.y, ws.warped);
    if(m_options.seed_search == Seed_search::FAST) // final rotation on the warped curve
      R = internal::best_rotation(ws.q1 * ws.warped.transpose(), m_options.allow_reflection);
    ws.aligned = R * ws.warped;
    normalize_srv(ws.aligned);
  }
  finish(ws.aligned);
  return srv_inner_product(ws.q1, ws.aligned);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_ELASTIC_CLOSED_CURVE_DISTANCE_IMPL_H
