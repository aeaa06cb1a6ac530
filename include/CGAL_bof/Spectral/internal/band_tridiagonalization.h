// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_BAND_TRIDIAGONALIZATION_H
#define CGAL_BOF_SPECTRAL_INTERNAL_BAND_TRIDIAGONALIZATION_H

// The reduction of a symmetric band matrix A (m × m, half-bandwidth b: A(i, j) = 0 for
// |i − j| > b) to tridiagonal form T = Qᵀ A Q by Givens rotations, each fill-in ("bulge")
// chased down the band before the next element is removed (Schwarz, "Tridiagonalization of a
// symmetric band matrix", Numer. Math. 12, 1968 — the algorithm of EISPACK's BANDR and, blocked,
// of LAPACK's DSBTRD). About (b − 1) m² / 2b rotations of O(b) flops each: O(b m²) instead of the
// 4/3 m³ of a dense Householder tridiagonalisation, which is what the Rayleigh–Ritz steps of block
// Lanczos save (the projected matrix of block Lanczos without restart is block tridiagonal with
// triangular coupling blocks, i.e. banded with b the block size).
//
// The rotations are recorded: the last r rows of Q are accumulated on the way (the residual test
// needs no more; they go to tridiagonal_qr()), and apply_q() multiplies vectors by Q afterwards
// (the wanted Ritz vectors, Q Z). Entries of A farther than b from the diagonal are not read:
// they are treated as zeros (for block Lanczos, the rounding-level coefficients of the full
// reorthogonalisation, O(ε ‖A‖), the size of the backward error of any eigensolver of A).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {

class Band_tridiagonalization
{
public:
  // A: symmetric (its lower band is read), b ≥ 1, r ≤ m the rows of Q to accumulate.
  void compute(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Index b, Eigen::Index r)
  {
    const Eigen::Index m = A.rows();
    m_m = m;
    m_b = std::max<Eigen::Index>(1, std::min(b, m - 1));
    m_rotations.clear();
    // About (b − 1) m² / 2b rotations.
    m_rotations.reserve(std::size_t(m_b - 1) * std::size_t(m) * std::size_t(m) / std::size_t(2 * m_b) + 2 * std::size_t(m));
    // The lower triangle in band storage, one more diagonal for the bulge: L(d, j) = W(j + d, j).
    m_l.setZero(m_b + 2, m);
    for(Eigen::Index j = 0; j < m; ++j)
      for(Eigen::Index d = 0; d <= m_b && j + d < m; ++d) m_l(d, j) = A(j + d, j);
    m_last.setZero(r, m);
    if(r > 0) m_last.rightCols(r).setIdentity();
    for(Eigen::Index j = 0; j + 2 < m; ++j)
      for(Eigen::Index k = std::min(m_b, m - 1 - j); k >= 2; --k)
      {
        // Remove W(j + k, j) with the rows j + k − 1, j + k; the rotation fills W(p + b, p − 1),
        // which the next one removes, b rows further down.
        Eigen::Index p = j + k, q = j;
        while(p < m)
        {
          rotate(p, q);
          q = p - 1;
          p += m_b;
        }
      }
    m_d = m_l.row(0).transpose();
    m_e = m > 1 ? Eigen::VectorXd(m_l.row(1).head(m - 1).transpose()) : Eigen::VectorXd();
  }

  const Eigen::VectorXd& diagonal() const { return m_d; }
  const Eigen::VectorXd& sub_diagonal() const { return m_e; }
  // The last r rows of Q (r × m).
  const Eigen::MatrixXd& last_rows_of_q() const { return m_last; }
  std::size_t number_of_rotations() const { return m_rotations.size(); }

  // Z ← Q Z (Z: m × p).
  void apply_q(Eigen::MatrixXd& Z) const
  {
    Eigen::MatrixXd Zt = Z.transpose(); // the rows of Z contiguous
    for(std::size_t k = m_rotations.size(); k-- > 0;)
    {
      const Rotation& g = m_rotations[k];
      double* x = Zt.col(g.p - 1).data();
      double* y = Zt.col(g.p).data();
      const double c = g.c, s = g.s;
      for(Eigen::Index i = 0; i < Zt.rows(); ++i)
      {
        const double u = x[i], v = y[i];
        x[i] = c * u - s * v;
        y[i] = s * u + c * v;
      }
    }
    Z = Zt.transpose();
  }

private:
  struct Rotation
  {
    Eigen::Index p; // on the rows and columns p − 1, p
    double c, s;
  };

  // W ← G W Gᵀ, G the rotation of the rows p − 1, p that zeroes W(p, q) (q < p − 1), on the
  // lower triangle only.
  void rotate(Eigen::Index p, Eigen::Index q)
  {
    const Eigen::Index ld = m_b + 2;
    double* L = m_l.data(); // W(i, j), i ≥ j, at L[(i − j) + j ld]
    auto at = [L, ld](Eigen::Index i, Eigen::Index j) -> double& { return L[(i - j) + j * ld]; };
    const double x = at(p - 1, q), y = at(p, q);
    if(y == 0) return;
    // No overflow or harmful underflow at the scales of a projected matrix (|entries| ≤ its norm).
    const double h = std::sqrt(x * x + y * y), c = x / h, s = y / h;
    // Left of the 2 × 2 block: W(p − 1, t), W(p, t) for t from p − b − 1 (the bulge) to p − 2.
    for(Eigen::Index t = std::max<Eigen::Index>(0, p - m_b - 1); t <= p - 2; ++t)
    {
      double& u = at(p - 1, t);
      double& v = at(p, t);
      const double uu = u, vv = v;
      u = c * uu + s * vv;
      v = c * vv - s * uu;
    }
    // The 2 × 2 block.
    {
      double& a = at(p - 1, p - 1);
      double& bb = at(p, p - 1);
      double& d = at(p, p);
      const double a0 = a, b0 = bb, d0 = d;
      a = c * c * a0 + 2 * c * s * b0 + s * s * d0;
      d = s * s * a0 - 2 * c * s * b0 + c * c * d0;
      bb = c * s * (d0 - a0) + (c * c - s * s) * b0;
    }
    // Below it: W(t, p − 1), W(t, p) for t from p + 1 to p + b (W(p + b, p − 1): the new bulge).
    const Eigen::Index hi = std::min(m_m - 1, p + m_b);
    for(Eigen::Index t = p + 1; t <= hi; ++t)
    {
      double& u = at(t, p - 1);
      double& v = at(t, p);
      const double uu = u, vv = v;
      u = c * uu + s * vv;
      v = c * vv - s * uu;
    }
    at(p, q) = 0;
    for(Eigen::Index i = 0; i < m_last.rows(); ++i)
    {
      const double u = m_last(i, p - 1), v = m_last(i, p);
      m_last(i, p - 1) = c * u + s * v;
      m_last(i, p) = c * v - s * u;
    }
    m_rotations.push_back(Rotation{p, c, s});
  }

  Eigen::Index m_m = 0, m_b = 1;
  Eigen::MatrixXd m_l, m_last;
  Eigen::VectorXd m_d, m_e;
  std::vector<Rotation> m_rotations;
};

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BAND_TRIDIAGONALIZATION_H
