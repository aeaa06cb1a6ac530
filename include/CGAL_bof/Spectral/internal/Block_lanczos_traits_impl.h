// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_TRAITS_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_TRAITS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/Block_lanczos_traits.h>: included by it
// in header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/Block_lanczos_traits.h>
#include <CGAL_bof/Spectral/Spectra_traits.h>
#include <CGAL_bof/Spectral/internal/block_lanczos.h>
#include <CGAL_bof/internal/seconds_since.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace CGAL_bof {

CGAL_BOF_INLINE bool Block_lanczos_traits::solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M,
                                                                          std::size_t k, Vector& values, Matrix& vectors,
                                                                          Eigensolver_report* report) const
{
  const auto start = std::chrono::steady_clock::now();
  Eigensolver_report local;
  Eigensolver_report& r = report ? *report : local;
  const Eigen::Index n = S.rows();
  const std::size_t margin = m_margin >= 0 ? static_cast<std::size_t>(m_margin) : (std::max)(std::size_t(10), k / 5);
  const Eigen::Index nev = (std::min)(static_cast<Eigen::Index>(k + margin), n - 1);
  const Eigen::Index b = (std::max)(1, (std::min)(16, m_block_size));
  const Eigen::Index m = (std::max)(static_cast<Eigen::Index>(std::ceil(std::max(1.2, m_subspace_factor) * double(nev))),
                                    nev + 2 * b);
  auto fallback = [&](const std::string& why) {
    const Spectra_traits spectra(m_shift_factor, m_margin, m_tolerance, m_max_restarts);
    const bool ok = spectra.solve_generalized_eigenproblem(S, M, k, values, vectors, &r);
    r.method = "Spectra shift-invert Lanczos (" + why + ")";
    r.total_seconds = internal::seconds_since(start);
    return ok;
  };
  if(static_cast<std::size_t>(n) < m_min_block_vertices) return fallback("fewer than " + std::to_string(m_min_block_vertices) + " vertices");
  if(k == 0 || static_cast<Eigen::Index>(k) >= n || m + 2 * b > n) return fallback("mesh too small for the block basis");
  if(!internal::is_diagonal(M)) return fallback("non-diagonal mass matrix");

  r = Eigensolver_report();
  r.requested = k;
  r.computed = static_cast<std::size_t>(nev);
  r.method = "block Lanczos";
  r.block_size = static_cast<std::size_t>(b);
  r.subspace_dimension = static_cast<std::size_t>(m);
  const Eigen::VectorXd mass = M.diagonal();
  const double trace_m = mass.sum();
  double sigma = -m_shift_factor / (trace_m > 0 ? trace_m : 1.0);
  for(int attempt = 0; attempt < 2; ++attempt)
  {
    if(attempt == 1) sigma *= 10;
    r.attempts = static_cast<std::size_t>(attempt + 1);
    r.shift = sigma;
    auto t0 = std::chrono::steady_clock::now();
    internal::Ldlt_block_shift_invert op;
    const bool factored = op.factorize(S, mass, sigma);
    r.factorization_seconds += internal::seconds_since(t0);
    if(!factored)
    {
      r.message = "the sparse LDLT factorisation of S - sigma*M failed (matrix not positive definite?)";
      continue;
    }
    internal::Block_lanczos_options o;
    o.wanted = nev;
    o.block_size = b;
    o.subspace = m;
    o.check_from = static_cast<Eigen::Index>(2.5 * double(nev));
    o.check_every = nev / 4;
    o.tolerance = m_tolerance;
    o.max_restarts = m_max_restarts;
    Eigen::VectorXd theta;
    Eigen::MatrixXd X;
    internal::Block_lanczos_outcome out;
    const bool ok = internal::block_lanczos_largest(
        [&op](const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::MatrixXd& res) { op.apply(in, res); }, n, o, theta, X, out);
    r.iterations = static_cast<std::size_t>(out.restarts);
    r.operations = out.applications;
    r.solve_seconds += out.apply_seconds;
    r.orthogonalization_seconds += out.orthogonalization_seconds;
    r.rayleigh_ritz_seconds += out.rayleigh_ritz_seconds;
    r.second_passes = out.second_passes;
    r.expansions = out.expansions;
    if(!ok)
    {
      r.message = out.message;
      break;
    }
    // θ descending ⇒ λ = σ + 1/θ ascending.
    const Eigen::Index kk = static_cast<Eigen::Index>(k);
    values.resize(kk);
    for(Eigen::Index i = 0; i < kk; ++i) values[i] = sigma + 1.0 / theta[i];
    vectors = mass.cwiseSqrt().cwiseInverse().asDiagonal() * X.leftCols(kk);
    r.converged = true;
    r.message.clear();
    r.total_seconds = internal::seconds_since(start);
    return true;
  }
  return fallback("block Lanczos failed: " + r.message);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_TRAITS_IMPL_H
