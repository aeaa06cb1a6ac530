// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/internal/warp_refinement.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/internal/warp_refinement.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE void factor_cyclic_tridiagonal(const std::vector<double>& diag, const std::vector<double>& off,
                                               Warp_refinement_buffers& b)
{
  const std::size_t T = diag.size(), L = T - 1;
  std::vector<double>& D = b.D;
  std::vector<double>& lsub = b.lsub; // L(j+1, j), j = 0..T-3
  std::vector<double>& last = b.last; // L(T-1, j), j = 0..T-2
  D.assign(T, 0.0);
  lsub.assign(T, 0.0);
  last.assign(T, 0.0);
  double dl = diag[L];
  for(std::size_t j = 0; j + 1 < T; ++j)
  {
    D[j] = (j == 0 ? diag[0] : diag[j] - lsub[j - 1] * lsub[j - 1] * D[j - 1]);
    double a_last = (j == 0 ? off[L] : 0.0) + (j + 2 == T ? off[j] : 0.0); // A(T-1, j)
    if(j > 0) a_last -= last[j - 1] * lsub[j - 1] * D[j - 1];
    last[j] = a_last / D[j];
    dl -= last[j] * last[j] * D[j];
    if(j + 2 < T) lsub[j] = off[j] / D[j];
  }
  D[L] = dl;
}

CGAL_BOF_INLINE void solve_factored_cyclic_tridiagonal(const std::vector<double>& rhs, std::vector<double>& x,
                                                       Warp_refinement_buffers& b)
{
  const std::vector<double>& D = b.D;
  const std::vector<double>& lsub = b.lsub;
  const std::vector<double>& last = b.last;
  const std::size_t T = D.size(), L = T - 1;
  std::vector<double>& z = b.z;
  z.assign(T, 0.0);
  // L z = rhs
  double zl = rhs[L];
  for(std::size_t j = 0; j + 1 < T; ++j)
  {
    z[j] = rhs[j] - (j > 0 ? lsub[j - 1] * z[j - 1] : 0.0);
    zl -= last[j] * z[j];
  }
  z[L] = zl;
  // D w = z, Lᵀ x = w
  x.assign(T, 0.0);
  x[L] = z[L] / D[L];
  for(std::size_t jj = L; jj-- > 0;)
  {
    double v = z[jj] / D[jj] - last[jj] * x[L];
    if(jj + 2 < T) v -= lsub[jj] * x[jj + 1];
    x[jj] = v;
  }
}

CGAL_BOF_INLINE void solve_factored_cyclic_tridiagonal_4(const double* const rhs[4], double* const x[4], Warp_refinement_buffers& b)
{
  // solve_factored_cyclic_tridiagonal() on four right-hand sides at once: the same operations on
  // each, interleaved (the recurrences are latency-bound one at a time).
  const double* D = b.D.data();
  const double* lsub = b.lsub.data();
  const double* last = b.last.data();
  const std::size_t T = b.D.size(), L = T - 1;
  b.z.resize(4 * T);
  double* z = b.z.data();
  double zl[4], xl[4];
  for(int c = 0; c < 4; ++c) zl[c] = rhs[c][L];
  for(std::size_t j = 0; j + 1 < T; ++j)
    for(int c = 0; c < 4; ++c)
    {
      z[4 * j + c] = rhs[c][j] - (j > 0 ? lsub[j - 1] * z[4 * (j - 1) + c] : 0.0);
      zl[c] -= last[j] * z[4 * j + c];
    }
  for(int c = 0; c < 4; ++c) x[c][L] = xl[c] = zl[c] / D[L];
  for(std::size_t jj = L; jj-- > 0;)
    for(int c = 0; c < 4; ++c)
    {
      double v = z[4 * jj + c] / D[jj] - last[jj] * xl[c];
      if(jj + 2 < T) v -= lsub[jj] * x[c][jj + 1];
      x[c][jj] = v;
    }
}

CGAL_BOF_INLINE void warped_srv(const Periodic_polygon& c, const std::vector<double>& g,
                       Eigen::Matrix<double, 3, Eigen::Dynamic>& y, Eigen::Matrix<double, 3, Eigen::Dynamic>& q)
{
  const Eigen::Index T = c.size();
  y.resize(3, T + 1);
  q.resize(3, T);
  for(Eigen::Index j = 0; j <= T; ++j) y.col(j) = c.point(g[std::size_t(j)]);
  for(Eigen::Index j = 0; j < T; ++j)
  {
    const Eigen::Vector3d v = double(T) * (y.col(j + 1) - y.col(j));
    const double n = v.norm();
    q.col(j) = n > 0 ? Eigen::Vector3d(v / std::sqrt(n)) : Eigen::Vector3d::Zero();
  }
}

CGAL_BOF_INLINE double normalized_inner_product(const Eigen::Matrix<double, 3, Eigen::Dynamic>& target,
                                       const Eigen::Matrix<double, 3, Eigen::Dynamic>& q)
{
  const double n2 = q.squaredNorm();
  return n2 > 0 ? target.cwiseProduct(q).sum() / std::sqrt(n2 * double(q.cols())) : -1.0;
}

CGAL_BOF_INLINE double refine_warp(const Eigen::Matrix<double, 3, Eigen::Dynamic>& q1, const Periodic_polygon& c,
                          std::vector<double>& g, Eigen::Matrix3d& R, bool allow_reflection, int max_iterations,
                          Warp_refinement_buffers& b, Eigen::Matrix<double, 3, Eigen::Dynamic>& q_out,
                          double relative_tolerance)
{
  const Eigen::Index T = c.size();
  const std::size_t n = std::size_t(T);
  const double t = double(T);
  const double min_gap = 1e-3;
  warped_srv(c, g, b.y, b.q);
  b.target = R.transpose() * q1;
  double f = normalized_inner_product(b.target, b.q);
  double lambda = 1e-4;
  b.B.resize(Eigen::Index(n), 3);
  b.X.resize(Eigen::Index(n), 3);
  b.col.resize(n);
  for(int it = 0; it < max_iterations; ++it)
  {
    // Jacobian blocks and the normal equations.
    const double rho = std::sqrt(b.q.squaredNorm() / t);
    b.diag.assign(n, 0.0);
    b.off.assign(n, 0.0);
    b.grad.assign(n, 0.0);
    b.B.setZero();
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    Eigen::Vector3d grad_w = Eigen::Vector3d::Zero();
    b.edges.resize(3, T + 1); // c'(g_j), each node shared by two residuals
    for(Eigen::Index j = 0; j <= T; ++j) b.edges.col(j) = c.edge(g[std::size_t(j)]);
    for(Eigen::Index j = 0; j < T; ++j)
    {
      const Eigen::Vector3d v = t * (b.y.col(j + 1) - b.y.col(j));
      const double nv = std::max(v.norm(), 1e-300);
      const Eigen::Vector3d u = v / nv;
      const double s = 1.0 / std::sqrt(nv);
      const Eigen::Vector3d e0 = b.edges.col(j);
      const Eigen::Vector3d e1 = b.edges.col(j + 1);
      // DQ(v) h = (h − ½ u (u·h)) / √|v|
      const Eigen::Vector3d jm = -t * s * (e0 - 0.5 * u.dot(e0) * u);
      const Eigen::Vector3d jp = t * s * (e1 - 0.5 * u.dot(e1) * u);
      const Eigen::Vector3d p = b.target.col(j);
      const Eigen::Vector3d r = b.q.col(j) - rho * p;
      const std::size_t j0 = std::size_t(j), j1 = (std::size_t(j) + 1) % n;
      b.diag[j0] += jm.squaredNorm();
      b.diag[j1] += jp.squaredNorm();
      b.off[j0] += jm.dot(jp);
      b.grad[j0] += jm.dot(r);
      b.grad[j1] += jp.dot(r);
      b.B.row(Eigen::Index(j0)) -= rho * jm.cross(p).transpose();
      b.B.row(Eigen::Index(j1)) -= rho * jp.cross(p).transpose();
      C += (rho * rho) * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
      grad_w += rho * p.cross(r);
    }
    double scale = C.trace();
    for(double d : b.diag) scale = std::max(scale, d);
    if(!(scale > 0)) break;
    bool accepted = false;
    for(int attempt = 0; attempt < 6 && !accepted; ++attempt)
    {
      b.damped.resize(n);
      b.rhs.resize(n);
      for(std::size_t j = 0; j < n; ++j)
      {
        b.damped[j] = b.diag[j] * (1 + lambda) + 1e-12 * scale;
        b.rhs[j] = -b.grad[j];
      }
      Eigen::Matrix3d Cd = C;
      Cd.diagonal() = Cd.diagonal() * (1 + lambda) + Eigen::Vector3d::Constant(1e-12 * scale);
      // Schur complement on the rotation block.
      factor_cyclic_tridiagonal(b.damped, b.off, b);
      b.delta.resize(n);
      const double* rhs[4] = {b.rhs.data(), b.B.col(0).data(), b.B.col(1).data(), b.B.col(2).data()};
      double* sol[4] = {b.delta.data(), b.X.col(0).data(), b.X.col(1).data(), b.X.col(2).data()};
      solve_factored_cyclic_tridiagonal_4(rhs, sol, b);
      Eigen::Vector3d By = Eigen::Vector3d::Zero();
      for(std::size_t j = 0; j < n; ++j) By += b.delta[j] * b.B.row(Eigen::Index(j)).transpose();
      const Eigen::Matrix3d S = Cd - b.B.transpose() * b.X;
      const Eigen::Vector3d w = S.ldlt().solve(-grad_w - By);
      for(std::size_t j = 0; j < n; ++j) b.delta[j] -= b.X.row(Eigen::Index(j)).dot(w);
      // Largest step keeping the nodes increasing.
      double alpha = 1;
      for(std::size_t j = 0; j < n; ++j)
      {
        const double gap = g[j + 1] - g[j];
        const double dd = b.delta[(j + 1) % n] - b.delta[j];
        if(dd < 0 && gap + alpha * dd < min_gap) alpha = std::max(0.0, 0.9 * (gap - min_gap) / -dd);
      }
      b.g_trial.resize(n + 1);
      for(std::size_t j = 0; j < n; ++j) b.g_trial[j] = g[j] + alpha * b.delta[j];
      b.g_trial[n] = b.g_trial[0] + t;
      warped_srv(c, b.g_trial, b.y, b.q_trial);
      const Eigen::Vector3d aw = alpha * w;
      const double angle = aw.norm();
      const Eigen::Matrix3d Rt =
          angle > 0 ? Eigen::Matrix3d(R * Eigen::AngleAxisd(angle, aw / angle).toRotationMatrix()) : R;
      b.target_trial = Rt.transpose() * q1;
      const double ft = normalized_inner_product(b.target_trial, b.q_trial);
      if(ft > f)
      {
        accepted = true;
        g = b.g_trial;
        b.q.swap(b.q_trial);
        lambda = std::max(lambda / 4, 1e-9);
        // The exact best rotation for the new warp (never worse than Rt).
        R = best_rotation(q1 * b.q.transpose(), allow_reflection);
        b.target = R.transpose() * q1;
        const double fr = std::max(ft, normalized_inner_product(b.target, b.q));
        if(fr == ft)
        {
          R = Rt;
          b.target = b.target_trial;
        }
        // Converged when the angle decreased by less than `relative_tolerance` of itself.
        const double d_old = std::acos(std::min(1.0, f)), d_new = std::acos(std::min(1.0, fr));
        f = fr;
        if(d_old - d_new <= relative_tolerance * d_new + 1e-10) it = max_iterations;
      }
      else
        lambda *= 8;
    }
    if(!accepted) break; // (when accepted, b.y holds the samples of the new warp)
  }
  const double nq = std::sqrt(b.q.squaredNorm() / t);
  q_out = R * b.q / nq;
  return f;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_IMPL_H
