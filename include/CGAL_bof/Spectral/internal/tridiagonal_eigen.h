// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_TRIDIAGONAL_EIGEN_H
#define CGAL_BOF_SPECTRAL_INTERNAL_TRIDIAGONAL_EIGEN_H

// Two kernels on a symmetric tridiagonal matrix T (diagonal d, off-diagonal e), for the
// Rayleigh–Ritz steps of block Lanczos, where only a few rows of the eigenvector matrix (to test
// convergence) and a few of its columns (the wanted Ritz vectors) are needed:
//
// - tridiagonal_qr(d, e, E): the eigenvalues of T by the implicit symmetric QR algorithm with
//   Wilkinson shifts (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 8.3.2–8.3.3), the
//   rotations applied to the r × m matrix E instead of an m × m one: on return E Z (Z the
//   orthogonal eigenvector matrix of T) — for E = the last rows of the Householder matrix of a
//   tridiagonalisation, the last rows of the eigenvectors of the original matrix, at O(r m) per
//   sweep instead of O(m²). Backward stable as the full algorithm.
// - tridiagonal_eigenvectors(d, e, values, Z): eigenvectors of T for given (accurate)
//   eigenvalues by inverse iteration (Gaussian elimination with partial pivoting on T − λI, two
//   solves), each then made orthogonal to the previous ones by two classical Gram–Schmidt passes,
//   so that Z has orthonormal columns to working precision (all previous ones, not only those of
//   a cluster: the norm of a projected matrix of shift-invert Lanczos is its largest eigenvalue,
//   1/|σ| for the constant mode, so that the wanted eigenvalues, 10⁵ times smaller, all lie within
//   the clustering distance of inverse iteration, 10⁻³ ‖T‖). The caller checks the residuals
//   (tridiagonal_residuals()).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL_bof {
namespace internal {

// False when the iteration did not converge (30 sweeps per eigenvalue).
inline bool tridiagonal_qr(Eigen::VectorXd& d, Eigen::VectorXd e, Eigen::MatrixXd& E)
{
  const Eigen::Index m = d.size();
  if(m <= 1) return true;
  const double eps = std::numeric_limits<double>::epsilon();
  Eigen::Index end = m - 1;
  long budget = 30 * long(m);
  while(end > 0)
  {
    for(Eigen::Index i = 0; i < end; ++i)
      if(std::abs(e[i]) <= eps * (std::abs(d[i]) + std::abs(d[i + 1]))) e[i] = 0;
    while(end > 0 && e[end - 1] == 0) --end;
    if(end == 0) break;
    if(--budget < 0) return false;
    Eigen::Index start = end - 1;
    while(start > 0 && e[start - 1] != 0) --start;
    // Wilkinson shift: the eigenvalue of the trailing 2 × 2 block nearer to d[end].
    const double t = 0.5 * (d[end - 1] - d[end]), b2 = e[end - 1] * e[end - 1];
    const double mu = d[end] - b2 / (t + (t >= 0 ? 1.0 : -1.0) * std::sqrt(t * t + b2));
    double x = d[start] - mu, z = e[start];
    for(Eigen::Index k = start; k < end; ++k)
    {
      // The rotation G on (k, k+1) with Gᵀ [x; z] = [r; 0]; T ← Gᵀ T G. Before it, x = T(k−1, k)
      // and z = T(k−1, k+1) is the bulge (for k > start), which it removes.
      const double r = std::sqrt(x * x + z * z); // no overflow at the scales of a projected matrix
      const double c = r > 0 ? x / r : 1.0, s = r > 0 ? z / r : 0.0;
      if(k > start) e[k - 1] = r;
      const double dk = d[k], dk1 = d[k + 1], ek = e[k];
      d[k] = c * c * dk + 2 * c * s * ek + s * s * dk1;
      d[k + 1] = s * s * dk - 2 * c * s * ek + c * c * dk1;
      e[k] = c * s * (dk1 - dk) + (c * c - s * s) * ek;
      if(k + 1 < end)
      {
        x = e[k];
        z = s * e[k + 1]; // the new bulge T(k, k+2)
        e[k + 1] *= c;
      }
      for(Eigen::Index row = 0; row < E.rows(); ++row)
      {
        const double a = E(row, k), bb = E(row, k + 1);
        E(row, k) = c * a + s * bb;
        E(row, k + 1) = -s * a + c * bb;
      }
    }
  }
  return true;
}

// Z (m × values.size()): unit eigenvectors of T for the eigenvalues `values`, orthonormal.
inline void tridiagonal_eigenvectors(const Eigen::VectorXd& d, const Eigen::VectorXd& e, const Eigen::VectorXd& values,
                                     Eigen::MatrixXd& Z)
{
  const Eigen::Index m = d.size(), p = values.size();
  Z.resize(m, p);
  if(m == 1)
  {
    Z.setOnes();
    return;
  }
  const double norm = d.cwiseAbs().maxCoeff() + 2 * e.cwiseAbs().maxCoeff();
  const double tiny = std::numeric_limits<double>::epsilon() * (norm > 0 ? norm : 1.0);
  const std::size_t msz = static_cast<std::size_t>(m);
  std::vector<double> dd(msz), dl(msz), du(msz), du2(msz);
  std::vector<char> swapped(msz);
  Eigen::VectorXd x(m);
  for(Eigen::Index j = 0; j < p; ++j)
  {
    // LU with partial pivoting of T − λI: U has two super-diagonals (du, du2), dl the multipliers.
    for(Eigen::Index i = 0; i < m; ++i) dd[i] = d[i] - values[j];
    for(Eigen::Index i = 0; i + 1 < m; ++i) dl[i] = du[i] = e[i];
    for(Eigen::Index i = 0; i + 1 < m; ++i)
    {
      du2[i] = 0;
      if(std::abs(dd[i]) >= std::abs(dl[i]))
      {
        swapped[i] = 0;
        if(dd[i] == 0) dd[i] = tiny;
        const double l = dl[i] / dd[i];
        dl[i] = l;
        dd[i + 1] -= l * du[i];
      }
      else
      {
        swapped[i] = 1;
        const double l = dd[i] / dl[i];
        dd[i] = dl[i];
        dl[i] = l;
        const double u = du[i];
        du[i] = dd[i + 1];
        dd[i + 1] = u - l * dd[i + 1];
        if(i + 2 < m)
        {
          du2[i] = du[i + 1];
          du[i + 1] = -l * du[i + 1];
        }
      }
    }
    if(dd[m - 1] == 0) dd[m - 1] = tiny;
    auto solve = [&]() {
      for(Eigen::Index i = 0; i + 1 < m; ++i)
      {
        if(!swapped[i]) x[i + 1] -= dl[i] * x[i];
        else
        {
          const double t = x[i];
          x[i] = x[i + 1];
          x[i + 1] = t - dl[i] * x[i];
        }
      }
      x[m - 1] /= dd[m - 1];
      x[m - 2] = (x[m - 2] - du[m - 2] * x[m - 1]) / dd[m - 2];
      for(Eigen::Index i = m - 3; i >= 0; --i) x[i] = (x[i] - du[i] * x[i + 1] - du2[i] * x[i + 2]) / dd[i];
      const double nx = x.norm();
      if(nx > 0 && std::isfinite(nx)) x /= nx;
      else x.setConstant(1.0 / std::sqrt(double(m)));
    };
    // A fixed start with components of both signs (deterministic).
    for(Eigen::Index i = 0; i < m; ++i) x[i] = 1.0 + 0.5 * std::sin(0.7 * double(i) + double(j));
    x.normalize();
    solve();
    solve();
    if(j > 0)
      for(int pass = 0; pass < 2; ++pass)
      {
        const Eigen::VectorXd h = Z.leftCols(j).transpose() * x;
        x.noalias() -= Z.leftCols(j) * h;
      }
    const double nx = x.norm();
    if(nx > 0) x /= nx;
    Z.col(j) = x;
  }
}

// ‖T zᵢ − λᵢ zᵢ‖ for every column zᵢ of Z.
inline Eigen::ArrayXd tridiagonal_residuals(const Eigen::VectorXd& d, const Eigen::VectorXd& e, const Eigen::VectorXd& values,
                                            const Eigen::MatrixXd& Z)
{
  const Eigen::Index m = d.size();
  Eigen::ArrayXd out(Z.cols());
  for(Eigen::Index j = 0; j < Z.cols(); ++j)
  {
    double s2 = 0;
    for(Eigen::Index i = 0; i < m; ++i)
    {
      double r = (d[i] - values[j]) * Z(i, j);
      if(i > 0) r += e[i - 1] * Z(i - 1, j);
      if(i + 1 < m) r += e[i] * Z(i + 1, j);
      s2 += r * r;
    }
    out[j] = std::sqrt(s2);
  }
  return out;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_TRIDIAGONAL_EIGEN_H
