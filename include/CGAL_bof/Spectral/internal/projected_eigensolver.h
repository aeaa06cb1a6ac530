// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_PROJECTED_EIGENSOLVER_H
#define CGAL_BOF_SPECTRAL_INTERNAL_PROJECTED_EIGENSOLVER_H

// The Rayleigh–Ritz step of block Lanczos (internal/block_lanczos.h).

#include <CGAL_bof/Spectral/internal/band_tridiagonalization.h>
#include <CGAL_bof/Spectral/internal/tridiagonal_eigen.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace CGAL_bof {
namespace internal {
namespace block_lanczos {

// Rayleigh–Ritz on the projected matrix Hm (mm × mm): its eigenvalues (descending), for each the
// residual coordinates B yₗ (B the coupling to the next block, yₗ the last block of the
// eigenvector), and the leading eigenvectors on demand. Hm is tridiagonalised (Householder, or
// Givens rotations within the band when the caller says it is banded),
// the eigenvalues and the last rows of the eigenvectors come from tridiagonal_qr() and the
// wanted eigenvectors from inverse iteration, each checked (‖T z − θ z‖ ≤ tolerance · |θ|, T the
// tridiagonal matrix); where a step fails, Eigen's dense solver (all eigenvectors, O(mm³) with a
// larger constant) replaces it.
class Projected_eigensolver
{
public:
  Eigen::VectorXd values; // descending
  Eigen::MatrixXd S;      // b × mm, column i for values[i]

  explicit Projected_eigensolver(double tolerance) : m_tolerance(tolerance) {}

  // bandwidth > 0: Hm is banded with that half-bandwidth (entries farther out are treated as
  // zeros) and is tridiagonalised by band_tridiagonalization.h, O(b mm²) instead of O(mm³).
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& Hm, const Eigen::MatrixXd& Bl, Eigen::Index bandwidth = 0)
  {
    const Eigen::Index mm = Hm.rows(), b = Bl.rows();
    m_dense = false;
    m_banded = bandwidth > 0 && bandwidth < mm - 1;
    Eigen::MatrixXd Eb;
    if(m_banded)
    {
      m_band.compute(Hm, bandwidth, b);
      m_d = m_band.diagonal();
      m_e = m_band.sub_diagonal();
      Eb = m_band.last_rows_of_q();
    }
    else
    {
      m_tri.compute(Hm);
      m_d = m_tri.diagonal();
      m_e = m_tri.subDiagonal();
      Eb = Eigen::MatrixXd::Zero(b, mm);
      Eb.rightCols(b).setIdentity();
      Eb = Eb * m_tri.matrixQ(); // the last b rows of Q
    }
    Eigen::VectorXd ev = m_d;
    if(!tridiagonal_qr(ev, m_e, Eb)) return compute_dense(Hm, Bl);
    std::vector<Eigen::Index> order(static_cast<std::size_t>(mm));
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::sort(order.begin(), order.end(), [&ev](Eigen::Index i, Eigen::Index j) { return ev[i] > ev[j]; });
    values.resize(mm);
    S.resize(b, mm);
    for(Eigen::Index i = 0; i < mm; ++i)
    {
      values[i] = ev[order[std::size_t(i)]];
      S.col(i).noalias() = Bl * Eb.col(order[std::size_t(i)]);
    }
    return true;
  }

  // Y (mm × p): the eigenvectors of values[0, p), orthonormal, and S's first p columns made
  // consistent with their signs. May switch to the dense solver, which then also replaces values
  // and S (the caller reads them after this call).
  bool vectors(const Eigen::Ref<const Eigen::MatrixXd>& Hm, const Eigen::MatrixXd& Bl, Eigen::Index p, Eigen::MatrixXd& Y)
  {
    if(!m_dense)
    {
      Eigen::MatrixXd Z;
      tridiagonal_eigenvectors(m_d, m_e, values.head(p), Z);
      // ‖Hm y − θ y‖ = ‖T z − θ z‖ up to the backward error of the tridiagonalisation.
      if((tridiagonal_residuals(m_d, m_e, values.head(p), Z) <= m_tolerance * values.head(p).array().abs()).all())
      {
        if(m_banded)
        {
          m_band.apply_q(Z);
          Y.swap(Z);
        }
        else
          Y = m_tri.matrixQ() * Z;
        // The residual coordinates of these pairs with the signs of these vectors (those of
        // compute() came from the QR's rotations: a thick restart needs the two to agree).
        S.leftCols(p).noalias() = Bl * Y.bottomRows(Bl.rows());
        return true;
      }
      if(!compute_dense(Hm, Bl)) return false;
    }
    const Eigen::Index mm = Hm.rows();
    Y.resize(mm, p);
    for(Eigen::Index i = 0; i < p; ++i) Y.col(i) = m_es.eigenvectors().col(mm - 1 - i);
    return true;
  }

private:
  bool compute_dense(const Eigen::Ref<const Eigen::MatrixXd>& Hm, const Eigen::MatrixXd& Bl)
  {
    m_dense = true;
    m_es.compute(Hm);
    if(m_es.info() != Eigen::Success) return false;
    values = m_es.eigenvalues().reverse();
    S.noalias() = Bl * m_es.eigenvectors().bottomRows(Bl.rows()).rowwise().reverse();
    return true;
  }

  Eigen::Tridiagonalization<Eigen::MatrixXd> m_tri;
  Band_tridiagonalization m_band;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> m_es;
  Eigen::VectorXd m_d, m_e;
  double m_tolerance;
  bool m_dense = false, m_banded = false;
};

} // namespace block_lanczos
} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_PROJECTED_EIGENSOLVER_H
