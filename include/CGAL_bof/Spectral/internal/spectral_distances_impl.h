// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_SPECTRAL_DISTANCES_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_SPECTRAL_DISTANCES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/spectral_distances.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/spectral_distances.h>

namespace CGAL_bof {

CGAL_BOF_INLINE void Spectral_embedding::distances_from(std::size_t source, Eigen::VectorXd& out) const
{
  const Eigen::Index n = m_coordinates.rows();
  out.resize(n);
  const auto s = m_coordinates.row(static_cast<Eigen::Index>(source));
  for(Eigen::Index v = 0; v < n; ++v) out[v] = (m_coordinates.row(v) - s).norm();
}

CGAL_BOF_INLINE std::size_t Spectral_embedding::farthest_from(std::size_t source) const
{
  Eigen::VectorXd d;
  distances_from(source, d);
  Eigen::Index best = 0;
  d.maxCoeff(&best);
  return static_cast<std::size_t>(best);
}

CGAL_BOF_INLINE std::pair<double, double> heat_kernel_signature_time_range(const Laplace_beltrami_eigenbasis& basis)
{
  const double c = 4.0 * std::log(10.0);
  return {c / basis.eigenvalue(basis.size() - 1), c / basis.eigenvalue(1)};
}

CGAL_BOF_INLINE std::vector<double> logarithmic_times(double t_min, double t_max, std::size_t m)
{
  std::vector<double> t(m);
  for(std::size_t i = 0; i < m; ++i)
  {
    const double s = m > 1 ? double(i) / double(m - 1) : 0.0;
    t[i] = std::exp(std::log(t_min) + s * (std::log(t_max) - std::log(t_min)));
  }
  return t;
}

CGAL_BOF_INLINE Eigen::MatrixXd heat_kernel_signatures(const Laplace_beltrami_eigenbasis& basis,
                                                       const std::vector<double>& times, bool normalize_by_trace)
{
  const Eigen::Index n = static_cast<Eigen::Index>(basis.number_of_vertices());
  Eigen::MatrixXd out(n, static_cast<Eigen::Index>(times.size()));
  const Eigen::MatrixXd sq = basis.eigenvectors().array().square().matrix();
  for(std::size_t j = 0; j < times.size(); ++j)
  {
    const Eigen::VectorXd w = (-basis.eigenvalues().array() * times[j]).exp().matrix();
    out.col(static_cast<Eigen::Index>(j)) = sq * w;
    if(normalize_by_trace) out.col(static_cast<Eigen::Index>(j)) /= w.sum();
  }
  internal::check_finite(out, "heat kernel signatures", "the signature (vertex row, time)");
  return out;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_SPECTRAL_DISTANCES_IMPL_H
