// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_IMPL_H

// Definitions of <CGAL_bof/Spectral/internal/block_lanczos.h>: included by it in header-only mode,
// compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/internal/block_kernels.h>
#include <CGAL_bof/Spectral/internal/block_lanczos.h>
#include <CGAL_bof/Spectral/internal/projected_eigensolver.h>
#include <CGAL_bof/internal/random.h>
#include <CGAL_bof/internal/seconds_since.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL_bof {
namespace internal {

namespace block_lanczos {

// S − s M for a diagonal M = diag(mass).
inline Eigen::SparseMatrix<double> shifted(const Eigen::SparseMatrix<double>& S, const Eigen::VectorXd& mass, double s)
{
  Eigen::SparseMatrix<double> A = S;
  for(Eigen::Index i = 0; i < A.rows(); ++i) A.coeffRef(i, i) -= s * mass[i];
  return A;
}

} // namespace block_lanczos

CGAL_BOF_INLINE bool Ldlt_block_shift_invert::factorize(const Eigen::SparseMatrix<double>& S, const Eigen::VectorXd& mass,
                                                        double sigma)
{
  m_n = S.rows();
  m_shifted = block_lanczos::shifted(S, mass, sigma);
  m_ldlt.compute(m_shifted);
  m_stale = false;
  if(m_ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd d = m_ldlt.vectorD();
  if(!(d.array() > 0).all()) return false;
  m_inv_d = d.cwiseInverse();
  m_sqrt_mass = mass.cwiseSqrt();
  // P A Pᵀ = L D Lᵀ with (P x)[indices[i]] = x[i].
  const auto& P = m_ldlt.permutationP().indices();
  m_perm.assign(P.data(), P.data() + m_n);
  point_at_factor();
  return true;
}

CGAL_BOF_INLINE void Ldlt_block_shift_invert::point_at_factor() const
{
  // The strictly lower part of L, compressed columns: Eigen's own storage when it holds exactly
  // that (Eigen 3.4 does: the unit diagonal is not stored), else a copy.
  const Eigen::SparseMatrix<double>& L = m_ldlt.matrixL().nestedExpression();
  bool strictly_lower = L.isCompressed();
  for(Eigen::Index j = 0; strictly_lower && j < m_n; ++j)
    for(Eigen::SparseMatrix<double>::InnerIterator it(L, j); it; ++it)
      if(it.row() <= j)
      {
        strictly_lower = false;
        break;
      }
  if(strictly_lower)
  {
    m_Lp = L.outerIndexPtr();
    m_Li = L.innerIndexPtr();
    m_Lx = L.valuePtr();
    return;
  }
  m_Lp_copy.assign(std::size_t(m_n) + 1, 0);
  m_Li_copy.clear();
  m_Lx_copy.clear();
  for(Eigen::Index j = 0; j < m_n; ++j)
  {
    for(Eigen::SparseMatrix<double>::InnerIterator it(L, j); it; ++it)
      if(it.row() > j)
      {
        m_Li_copy.push_back(int(it.row()));
        m_Lx_copy.push_back(it.value());
      }
    m_Lp_copy[std::size_t(j) + 1] = int(m_Li_copy.size());
  }
  m_Lp = m_Lp_copy.data();
  m_Li = m_Li_copy.data();
  m_Lx = m_Lx_copy.data();
}

CGAL_BOF_INLINE std::ptrdiff_t Ldlt_block_shift_invert::count_eigenvalues_below(const Eigen::SparseMatrix<double>& S,
                                                                                const Eigen::VectorXd& mass, double tau)
{
  m_ldlt.factorize(block_lanczos::shifted(S, mass, tau)); // overwrites the factor of S − σM: restored by the next apply()
  m_stale = true;
  if(m_ldlt.info() != Eigen::Success) return -1;
  const Eigen::VectorXd d = m_ldlt.vectorD();
  if(!d.allFinite()) return -1;
  return std::ptrdiff_t((d.array() < 0).count());
}

CGAL_BOF_INLINE void Ldlt_block_shift_invert::apply(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& Y) const
{
  if(m_stale) // after an inertia count: the same numeric factorisation again, the same bits
  {
    m_ldlt.factorize(m_shifted);
    m_stale = false;
    point_at_factor();
  }
  const Eigen::Index n = m_n, b = X.cols();
  Y.resize(n, b);
  for(Eigen::Index c0 = 0; c0 < b; c0 += 16)
  {
    const Eigen::Index w = std::min<Eigen::Index>(16, b - c0);
    const int B = block_kernels::padded_width(w);
    m_z.assign(std::size_t(n) * std::size_t(B), 0.0);
    for(Eigen::Index c = 0; c < w; ++c)
      for(Eigen::Index i = 0; i < n; ++i)
        m_z[std::size_t(m_perm[std::size_t(i)]) * std::size_t(B) + std::size_t(c)] = m_sqrt_mass[i] * X(i, c0 + c);
    const int nn = int(n);
    const int *Lp = m_Lp, *Li = m_Li;
    const double *Lx = m_Lx, *inv_d = m_inv_d.data();
    switch(B)
    {
    case 4: block_kernels::ldlt_solve<4>(nn, Lp, Li, Lx, inv_d, m_z.data()); break;
    case 8: block_kernels::ldlt_solve<8>(nn, Lp, Li, Lx, inv_d, m_z.data()); break;
    default: block_kernels::ldlt_solve<16>(nn, Lp, Li, Lx, inv_d, m_z.data()); break;
    }
    for(Eigen::Index c = 0; c < w; ++c)
      for(Eigen::Index i = 0; i < n; ++i)
        Y(i, c0 + c) = m_sqrt_mass[i] * m_z[std::size_t(m_perm[std::size_t(i)]) * std::size_t(B) + std::size_t(c)];
  }
}

namespace block_lanczos {

// Advises the kernel to back a large matrix with transparent huge pages (Linux; elsewhere, and
// for matrices under 8 MiB, nothing): the first write of each 4 KiB page is a page fault, and at
// 50k vertices (a basis of 150 MB, 38,000 pages; the Ritz vectors, 38 MB) the faults cost a
// fifth of the reorthogonalisation. Advice only: the results do not depend on it. The 2 MiB
// pages inside the range are used; malloc returns such large blocks from mmap, page-aligned.
inline void advise_huge_pages(Eigen::MatrixXd& A)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::size_t huge = std::size_t(2) << 20, bytes = std::size_t(A.size()) * sizeof(double);
  if(bytes < 4 * huge) return;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(A.data()), end = begin + bytes;
  const std::uintptr_t first = (begin + huge - 1) / huge * huge, last = end / huge * huge;
  if(last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)A;
#endif
}

template <int B>
void gram_schmidt_kernels(const double* V, Eigen::Index ldv, Eigen::Index n, Eigen::Index c, double* rows, double* coef)
{
  block_kernels::project<B>(V, ldv, n, c, rows, coef);
  block_kernels::accumulate<B, -1>(V, ldv, n, c, coef, rows);
}

// One pass of block Gram–Schmidt: C = Vᵀ W, W −= V C, for W (n × b, column-major, b ≤ 16).
// Against the columns [first, first + c) of V.
inline void gram_schmidt_pass(const Eigen::MatrixXd& Vfull, Eigen::Index first, Eigen::Index c, Eigen::MatrixXd& W,
                              Eigen::MatrixXd& C, std::vector<double>& rows, std::vector<double>& coef)
{
  const Eigen::Index n = W.rows(), b = W.cols();
  const int B = block_kernels::padded_width(b);
  rows.assign(std::size_t(n * B), 0.0);
  for(Eigen::Index k = 0; k < b; ++k)
    for(Eigen::Index i = 0; i < n; ++i) rows[std::size_t(i * B + k)] = W(i, k);
  coef.resize(std::size_t(c * B));
  const Eigen::Index ldv = Vfull.rows();
  const double* V = Vfull.data() + first * ldv;
  switch(B)
  {
  case 4: gram_schmidt_kernels<4>(V, ldv, n, c, rows.data(), coef.data()); break;
  case 8: gram_schmidt_kernels<8>(V, ldv, n, c, rows.data(), coef.data()); break;
  default: gram_schmidt_kernels<16>(V, ldv, n, c, rows.data(), coef.data()); break;
  }
  C.resize(c, b);
  for(Eigen::Index k = 0; k < b; ++k)
  {
    for(Eigen::Index i = 0; i < n; ++i) W(i, k) = rows[std::size_t(i * B + k)];
    for(Eigen::Index j = 0; j < c; ++j) C(j, k) = coef[std::size_t(j * B + k)];
  }
}

// U = V[:, 0:c] Y (Y is c × p), sixteen columns of U at a time.
inline void multiply_basis(const Eigen::MatrixXd& Vfull, Eigen::Index c, const Eigen::MatrixXd& Y, Eigen::MatrixXd& U,
                           std::vector<double>& rows, std::vector<double>& coef)
{
  const Eigen::Index n = Vfull.rows(), p = Y.cols();
  if(U.rows() != n || U.cols() != p)
  {
    U.resize(n, p);
    advise_huge_pages(U);
  }
  for(Eigen::Index g = 0; g < p; g += 16)
  {
    const Eigen::Index w = (std::min<Eigen::Index>)(16, p - g);
    coef.assign(std::size_t(c * 16), 0.0);
    for(Eigen::Index j = 0; j < c; ++j)
      for(Eigen::Index k = 0; k < w; ++k) coef[std::size_t(j * 16 + k)] = Y(j, g + k);
    rows.assign(std::size_t(n * 16), 0.0);
    block_kernels::accumulate<16, 1>(Vfull.data(), Vfull.rows(), n, c, coef.data(), rows.data());
    for(Eigen::Index k = 0; k < w; ++k)
      for(Eigen::Index i = 0; i < n; ++i) U(i, g + k) = rows[std::size_t(i * 16 + k)];
  }
}

// Q (n × b) with orthonormal columns spanning W's, W = Q R (R upper triangular, b × b); qr keeps
// its storage from one call to the next.
inline void thin_qr(const Eigen::MatrixXd& W, Eigen::MatrixXd& Q, Eigen::MatrixXd& R, Eigen::HouseholderQR<Eigen::MatrixXd>& qr)
{
  const Eigen::Index n = W.rows(), b = W.cols();
  qr.compute(W);
  R = qr.matrixQR().topRows(b).triangularView<Eigen::Upper>();
  Q.setIdentity(n, b);
  Q.applyOnTheLeft(qr.householderQ());
}


} // namespace block_lanczos

CGAL_BOF_INLINE bool block_lanczos_largest(const Block_operator& op, Eigen::Index n, const Block_lanczos_options& o,
                                           Eigen::VectorXd& theta, Eigen::MatrixXd& X, Block_lanczos_outcome& out)
{
  using namespace block_lanczos;
  out = Block_lanczos_outcome();
  const Eigen::Index b = o.block_size, m = o.subspace, nev = o.wanted;
  if(b < 1 || nev < 1 || m < nev + 2 * b || m + 2 * b > n)
  {
    out.message = "block Lanczos: inconsistent sizes (n = " + std::to_string(n) + ", wanted = " + std::to_string(nev) +
                  ", block = " + std::to_string(b) + ", subspace = " + std::to_string(m) + ")";
    return false;
  }
  const Eigen::Index cap = m + 2 * b;
  Eigen::MatrixXd V(n, cap);
  advise_huge_pages(V);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(cap, cap);
  Eigen::MatrixXd W, Q1, Q, R1, R2, Cl, C1, C2, C, Ry, U;
  std::vector<double> rows, coef;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  Projected_eigensolver pe(o.tolerance);
  Random rng(o.seed);
  auto random_block = [&](Eigen::Ref<Eigen::MatrixXd> Z) {
    for(Eigen::Index c = 0; c < Z.cols(); ++c)
      for(Eigen::Index i = 0; i < Z.rows(); ++i) Z(i, c) = rng.uniform(-0.5, 0.5);
  };

  // Start block.
  W.resize(n, b);
  random_block(W);
  thin_qr(W, Q, R1, qr);
  V.leftCols(b) = Q;
  Eigen::Index cur = b; // basis columns; the last block [cur − b, cur) is the one expanded next

  // Convergence is checked (a Rayleigh–Ritz step) from `check_from` basis vectors on, every
  // `check_every`, and at `subspace`, where the basis is restarted if not converged.
  const Eigen::Index check_every = std::max<Eigen::Index>(b, o.check_every);
  Eigen::Index next_check = std::min(m, std::max<Eigen::Index>(o.check_from, nev + b));
  for(;;)
  {
    while(cur - b < next_check)
    {
      auto t0 = std::chrono::steady_clock::now();
      op(V.middleCols(cur - b, b), W);
      out.applications += std::size_t(b);
      ++out.expansions;
      out.apply_seconds += seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      const auto Vc = V.leftCols(cur);
      // The three-term recurrence first: against the last two blocks, where A V_j has its large
      // components (after a thick restart, also the kept Ritz vectors: the test below catches it).
      const Eigen::Index lo = std::max<Eigen::Index>(0, cur - 2 * b);
      gram_schmidt_pass(V, lo, cur - lo, W, Cl, rows, coef);
      const Eigen::RowVectorXd in_norms = W.colwise().norm();
      // Then a full pass.
      gram_schmidt_pass(V, 0, cur, W, C1, rows, coef);
      C1.middleRows(lo, cur - lo) += Cl;
      thin_qr(W, Q1, R1, qr);
      // Another full pass unless no column lost more than 1 − 1/√2 of its norm in the full one
      // (Daniel, Gragg, Kaufman & Stewart 1976: then it is orthogonal to working precision).
      bool second = false;
      for(Eigen::Index c = 0; c < b; ++c)
        if(!(std::abs(R1(c, c)) > 0.7071 * in_norms[c])) second = true;
      if(!second)
      {
        Q.swap(Q1);
        R2.setIdentity(b, b);
        C = C1;
      }
      else
      {
        ++out.second_passes;
        gram_schmidt_pass(V, 0, cur, Q1, C2, rows, coef);
        C = C1;
        C.noalias() += C2 * R1;
        // Breakdown: a column the second pass found (almost) inside the basis was rounding noise.
        for(Eigen::Index c = 0; c < b; ++c)
          if(Q1.col(c).norm() < 0.5)
          {
            R1.row(c).setZero();
            random_block(Q1.col(c));
            for(int pass = 0; pass < 2; ++pass)
            {
              const Eigen::VectorXd h = Vc.transpose() * Q1.col(c);
              Q1.col(c).noalias() -= Vc * h;
            }
          }
        thin_qr(Q1, Q, R2, qr);
      }
      V.middleCols(cur, b) = Q;
      H.block(0, cur - b, cur, b) = C;
      H.block(cur - b, 0, b, cur) = C.transpose();
      Ry.noalias() = R2 * R1;
      H.block(cur, cur - b, b, b) = Ry;
      H.block(cur - b, cur, b, b) = Ry.transpose();
      cur += b;
      out.orthogonalization_seconds += seconds_since(t0);
    }

    // Rayleigh–Ritz on the basis [0, mm); the block [mm, mm + b) is the next one.
    auto t0 = std::chrono::steady_clock::now();
    const Eigen::Index mm = cur - b;
    const auto Hm = H.topLeftCorner(mm, mm);
    const Eigen::MatrixXd Bl = H.block(mm, mm - b, b, b);
    auto projection_failed = [&]() {
      out.message = "block Lanczos: the eigensolver of the projected matrix failed";
      return false;
    };
    // Before any restart Hm is block tridiagonal with upper-triangular coupling blocks (R of the
    // QR of each new block): banded, half-bandwidth b, up to the rounding-level coefficients of
    // the full reorthogonalisation, which the band reduction drops. After a restart it has an
    // arrow shape: dense.
    if(!pe.compute(Hm, Bl, out.restarts == 0 ? b : 0)) return projection_failed();
    // Converged pairs: ‖A x − θ x‖ = ‖B yₗ‖ ≤ tolerance · θ.
    auto count_converged = [&]() {
      Eigen::Index c = 0;
      for(Eigen::Index i = 0; i < nev; ++i)
        if(pe.S.col(i).norm() <= o.tolerance * std::abs(pe.values[i])) ++c;
      return c;
    };
    Eigen::Index nconv = count_converged();
    if(nconv == nev)
    {
      Eigen::MatrixXd Ysel;
      if(!pe.vectors(Hm, Bl, nev, Ysel)) return projection_failed();
      if(count_converged() == nev) // the same test again if the dense solver took over
      {
        theta = pe.values.head(nev);
        multiply_basis(V, mm, Ysel, X, rows, coef);
        out.next_ritz_value = mm > nev ? pe.values[nev] : std::numeric_limits<double>::quiet_NaN();
        out.rayleigh_ritz_seconds += seconds_since(t0);
        out.converged = true;
        return true;
      }
      nconv = count_converged();
    }
    if(mm < m) // an early check: go on expanding
    {
      next_check = std::min(m, mm + check_every);
      out.rayleigh_ritz_seconds += seconds_since(t0);
      continue;
    }
    if(out.restarts >= o.max_restarts)
    {
      out.message = "block Lanczos did not converge (" + std::to_string(o.max_restarts) + " restarts, " +
                    std::to_string(nconv) + " of " + std::to_string(nev) + " pairs converged)";
      out.rayleigh_ritz_seconds += seconds_since(t0);
      return false;
    }
    // Thick restart from the p largest Ritz vectors and the next block.
    const Eigen::Index p = std::min(mm - b, nev + std::min(nconv, (mm - nev) / 2));
    Eigen::MatrixXd Ysel;
    if(!pe.vectors(Hm, Bl, p, Ysel)) return projection_failed();
    const Eigen::MatrixXd Ssel = pe.S.leftCols(p);
    const Eigen::VectorXd tsel = pe.values.head(p);
    multiply_basis(V, mm, Ysel, U, rows, coef);
    V.leftCols(p) = U;
    V.middleCols(p, b) = V.middleCols(mm, b).eval();
    H.setZero();
    H.topLeftCorner(p, p).diagonal() = tsel;
    H.block(p, 0, b, p) = Ssel;
    H.block(0, p, p, b) = Ssel.transpose();
    cur = p + b;
    next_check = std::min(m, p + check_every);
    ++out.restarts;
    out.rayleigh_ritz_seconds += seconds_since(t0);
  }
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_IMPL_H
