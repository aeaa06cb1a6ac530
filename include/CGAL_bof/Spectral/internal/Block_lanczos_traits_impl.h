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
#include <limits>
#include <string>
#include <vector>

namespace CGAL_bof {

namespace internal {

// A threshold τ for the inertia check of the ascending eigenvalues `values` computed (of which
// the first k are wanted) and an upper bound `next` of the next eigenvalue (NaN when unknown): in
// the first gap above the k-th value wider than 1e-7 of it — between two computed values or the
// last one and `next` — else in the nearest such gap below (a cluster at the end of the wanted
// range is then not covered); `below` receives how many computed values lie under τ. False when
// no gap is found.
inline bool inertia_threshold(const Eigen::VectorXd& values, Eigen::Index k, double next, double& tau, Eigen::Index& below)
{
  const Eigen::Index nev = values.size();
  const double min_gap = 1e-7 * (std::max)(std::abs(values[k - 1]), 1e-300);
  auto upper = [&](Eigen::Index j) { return j < nev ? values[j] : next; }; // the value above a gap
  for(Eigen::Index j = k; j <= nev; ++j)
    if(std::isfinite(upper(j)) && upper(j) - values[j - 1] > min_gap)
    {
      tau = 0.5 * (values[j - 1] + upper(j));
      below = j;
      return true;
    }
  for(Eigen::Index j = k - 1; j >= 1; --j)
    if(values[j] - values[j - 1] > min_gap)
    {
      tau = 0.5 * (values[j] + values[j - 1]);
      below = j;
      return true;
    }
  return false;
}

} // namespace internal

CGAL_BOF_INLINE bool Block_lanczos_traits::solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M,
                                                                          std::size_t k, Vector& values, Matrix& vectors,
                                                                          Eigensolver_report* report) const
{
  const auto start = std::chrono::steady_clock::now();
  Eigensolver_report local;
  Eigensolver_report& r = report ? *report : local;
  const Eigen::Index n = S.rows();
  // Pairs computed: k + margin when a margin is given; by default k, certified by the inertia
  // count, then k + max(10, k/5) and k + 2 max(10, k/5) if the count finds an eigenvalue missed.
  const std::size_t guard = (std::max)(std::size_t(10), k / 5);
  std::vector<Eigen::Index> nevs;
  if(m_margin >= 0) nevs.push_back(static_cast<Eigen::Index>(k) + m_margin);
  else
    for(std::size_t g : {std::size_t(0), guard, 2 * guard}) nevs.push_back(static_cast<Eigen::Index>(k + g));
  for(Eigen::Index& v : nevs) v = (std::min)(v, n - 1);
  nevs.erase(std::unique(nevs.begin(), nevs.end()), nevs.end());
  const Eigen::Index b = (std::max)(1, (std::min)(16, m_block_size));
  auto subspace = [&](Eigen::Index nev) {
    return (std::max)(static_cast<Eigen::Index>(std::ceil(std::max(1.2, m_subspace_factor) * double(nev))), nev + 2 * b);
  };
  auto fallback = [&](const std::string& why) {
    const Spectra_traits spectra(m_shift_factor, m_margin, m_tolerance, m_max_restarts);
    const bool ok = spectra.solve_generalized_eigenproblem(S, M, k, values, vectors, &r);
    r.method = "Spectra shift-invert Lanczos (" + why + ")";
    r.total_seconds = internal::seconds_since(start);
    return ok;
  };
  if(static_cast<std::size_t>(n) < m_min_block_vertices && k < m_min_block_pairs)
    return fallback("fewer than " + std::to_string(m_min_block_vertices) + " vertices and " +
                    std::to_string(m_min_block_pairs) + " pairs");
  if(k == 0 || static_cast<Eigen::Index>(k) >= n || subspace(nevs.front()) + 2 * b > n)
    return fallback("mesh too small for the block basis");
  if(!internal::is_diagonal(M)) return fallback("non-diagonal mass matrix");

  r = Eigensolver_report();
  r.requested = k;
  r.method = "block Lanczos";
  r.block_size = static_cast<std::size_t>(b);
  const Eigen::VectorXd mass = M.diagonal();
  const double trace_m = mass.sum();
  double sigma = -m_shift_factor / (trace_m > 0 ? trace_m : 1.0);
  std::string missed;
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
    bool failed = false;
    for(const Eigen::Index nev : nevs)
    {
      const Eigen::Index m = subspace(nev);
      if(m + 2 * b > n) break;
      r.computed = static_cast<std::size_t>(nev);
      r.subspace_dimension = static_cast<std::size_t>(m);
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
        failed = true;
        break;
      }
      // θ descending ⇒ λ = σ + 1/θ ascending.
      Eigen::VectorXd lambda(nev);
      for(Eigen::Index i = 0; i < nev; ++i) lambda[i] = sigma + 1.0 / theta[i];
      const double next = out.next_ritz_value > 0 ? sigma + 1.0 / out.next_ritz_value
                                                  : std::numeric_limits<double>::quiet_NaN();
      // The inertia check: as many eigenvalues of the pencil below τ as were found there.
      t0 = std::chrono::steady_clock::now();
      double tau = 0;
      Eigen::Index below = 0;
      std::ptrdiff_t count = -1;
      if(internal::inertia_threshold(lambda, static_cast<Eigen::Index>(k), next, tau, below)) count = op.count_eigenvalues_below(S, mass, tau);
      r.inertia_seconds += internal::seconds_since(t0);
      r.inertia_threshold = tau;
      r.inertia_count = count;
      if(count > std::ptrdiff_t(below))
      {
        missed = std::to_string(count) + " eigenvalues below " + std::to_string(tau) + ", " + std::to_string(below) +
                 " found with " + std::to_string(nev) + " pairs";
        continue;
      }
      const Eigen::Index kk = static_cast<Eigen::Index>(k);
      values = lambda.head(kk);
      // φ = M^{-1/2} ψ, in place (at 50k vertices a new n × k matrix costs 10,000 page faults).
      if(X.cols() > kk) X.conservativeResize(Eigen::NoChange, kk);
      X.array().colwise() /= mass.array().sqrt();
      vectors.swap(X);
      r.converged = true;
      r.message.clear();
      r.total_seconds = internal::seconds_since(start);
      return true;
    }
    if(!failed && !missed.empty()) break; // converged but incomplete: Spectra with the margin
  }
  return fallback(missed.empty() ? "block Lanczos failed: " + r.message : "the block result missed eigenvalues: " + missed);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_TRAITS_IMPL_H
