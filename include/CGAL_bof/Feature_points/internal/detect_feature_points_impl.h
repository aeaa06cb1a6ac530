// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_FEATURE_POINTS_INTERNAL_DETECT_FEATURE_POINTS_IMPL_H
#define CGAL_BOF_FEATURE_POINTS_INTERNAL_DETECT_FEATURE_POINTS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Feature_points/detect_feature_points.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Feature_points/detect_feature_points.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace CGAL_bof {

CGAL_BOF_INLINE double Diffusion_extremity_detector::large_time(const Laplace_beltrami_eigenbasis& basis) const
{
  return m_t_large > 0 ? m_t_large : 4.0 * std::log(10.0) / basis.eigenvalue(1);
}

CGAL_BOF_INLINE double Diffusion_extremity_detector::small_time(const Laplace_beltrami_eigenbasis& basis) const
{
  const std::size_t m = std::min<std::size_t>(14, basis.size() - 1);
  const double limit = 4.0 * std::log(10.0) / basis.eigenvalue(basis.size() - 1);
  const double t = m_t_small > 0 ? m_t_small : 4.0 * std::log(10.0) / basis.eigenvalue(m);
  return std::max(t, limit);
}

CGAL_BOF_INLINE std::vector<std::size_t> Diffusion_extremity_detector::detect(
    const internal::Mesh_topology& topology, const Laplace_beltrami_eigenbasis& basis) const
{
  const std::size_t n = basis.number_of_vertices();
  if(n != topology.number_of_vertices())
    throw Invalid_input("mesh", "the eigenbasis has " + std::to_string(n) + " rows but the mesh has " +
                                    std::to_string(topology.number_of_vertices()) + " vertices");
  if(basis.size() < 3) throw Invalid_input("mesh", "feature points need an eigenbasis of at least 3 eigenpairs");
  internal::debug_check_finite(basis.eigenvalues(), "feature points", "an eigenvalue of the eigenbasis", "mesh");
  internal::debug_check_finite(basis.eigenvectors(), "feature points", "an eigenvector entry of the eigenbasis", "mesh");
  const double tl = large_time(basis), ts = small_time(basis);
  internal::check_finite(tl, "feature points", "the large diffusion time t_L", "mesh");
  internal::check_finite(ts, "feature points", "the small diffusion time t_S", "mesh");

  // 1. farthest pair at the large time, double sweep until stable.
  const Spectral_embedding large(basis, Diffusion_distance(tl));
  std::size_t v1 = large.farthest_from(0), v2 = large.farthest_from(v1);
  for(int it = 0; it < 8; ++it)
  {
    const std::size_t w = large.farthest_from(v2);
    if(w == v1) break;
    v1 = v2;
    v2 = w;
  }
  if(v1 == v2) v2 = large.farthest_from(v1);
  if(v1 == v2) throw Invalid_input("mesh", "all vertices coincide in the diffusion embedding (degenerate mesh)");

  // 2. the two small-time functions.
  std::vector<Eigen::VectorXd> f(2);
  const std::size_t src[2] = {v1, v2};
  Eigen::VectorXd score = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  if(m_rule == Extremum_rule::HEAT_KERNEL_MINIMUM)
  {
    const Eigen::VectorXd w = (-basis.eigenvalues().array() * ts).exp().matrix();
    for(int j = 0; j < 2; ++j)
    {
      const Eigen::VectorXd row = basis.eigenvectors().row(static_cast<Eigen::Index>(src[j])).transpose();
      f[static_cast<std::size_t>(j)] = basis.eigenvectors() * w.cwiseProduct(row);
      score -= f[static_cast<std::size_t>(j)];
    }
  }
  else
  {
    const Spectral_embedding small(basis, Diffusion_distance(ts));
    for(int j = 0; j < 2; ++j)
    {
      small.distances_from(src[j], f[static_cast<std::size_t>(j)]);
      score += f[static_cast<std::size_t>(j)];
    }
  }
  // A NaN would silently lose its extrema (comparisons with NaN are false).
  internal::check_finite(f[0], "feature points", "the small-time function of v1 (vertex row)", "mesh");
  internal::check_finite(f[1], "feature points", "the small-time function of v2 (vertex row)", "mesh");
  const bool want_max = m_rule == Extremum_rule::DIFFUSION_DISTANCE_MAXIMUM;

  // 3. strict 1-ring extrema, ties broken by row.
  auto is_extremum = [&](const Eigen::VectorXd& g, std::size_t v) {
    auto rg = topology.ring(v);
    if(rg.first == rg.second) return false;
    for(const int* p = rg.first; p != rg.second; ++p)
    {
      const std::size_t u = static_cast<std::size_t>(*p);
      const double a = g[static_cast<Eigen::Index>(v)], b = g[static_cast<Eigen::Index>(u)];
      const bool beats = want_max ? (a > b || (a == b && v < u)) : (a < b || (a == b && v < u));
      if(!beats) return false;
    }
    return true;
  };
  std::vector<char> in_e2(n, 0);
  std::vector<std::size_t> e1;
  for(std::size_t v = 0; v < n; ++v)
  {
    if(is_extremum(f[0], v)) e1.push_back(v);
    if(is_extremum(f[1], v)) in_e2[v] = 1;
  }

  // 4. intersection within a few rings, then merge.
  std::vector<int> hood;
  std::vector<char> mark(n, 0);
  std::vector<std::size_t> candidates;
  for(std::size_t u : e1)
  {
    topology.ring_neighbourhood(u, m_intersection_radius, hood, mark);
    for(int w : hood)
      if(in_e2[static_cast<std::size_t>(w)])
      {
        candidates.push_back(u);
        break;
      }
  }
  std::sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
    const double sa = score[static_cast<Eigen::Index>(a)], sb = score[static_cast<Eigen::Index>(b)];
    return sa != sb ? sa > sb : a < b;
  });
  std::vector<std::size_t> result = {v1, v2};
  std::vector<char> blocked(n, 0);
  for(std::size_t a : result)
  {
    topology.ring_neighbourhood(a, m_merge_radius, hood, mark);
    for(int w : hood) blocked[static_cast<std::size_t>(w)] = 1;
  }
  for(std::size_t c : candidates)
  {
    if(blocked[c]) continue;
    result.push_back(c);
    topology.ring_neighbourhood(c, m_merge_radius, hood, mark);
    for(int w : hood) blocked[static_cast<std::size_t>(w)] = 1;
  }
  return result;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_FEATURE_POINTS_INTERNAL_DETECT_FEATURE_POINTS_IMPL_H
