// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_SQUARE_ROOT_VELOCITY_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_SQUARE_ROOT_VELOCITY_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/Square_root_velocity.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/Square_root_velocity.h>

#include <Eigen/Dense>

namespace CGAL_bof {

CGAL_BOF_INLINE void validate_closed_curve_samples(const Srv_matrix& x, const std::string& source)
{
  const Eigen::Index T = x.cols();
  if(T < 4)
    throw Invalid_input(source, "a closed curve needs at least 4 samples (got " + std::to_string(T) + ")");
  for(Eigen::Index j = 0; j < T; ++j)
    if(!x.col(j).allFinite())
      throw Invalid_input(source, "sample " + std::to_string(j) + " has a non-finite (NaN or infinite) coordinate");
  double length = 0;
  for(Eigen::Index j = 0; j < T; ++j) length += (x.col((j + 1) % T) - x.col(j)).norm();
  if(!(length > 0) || !std::isfinite(length))
    throw Invalid_input(source, "the curve has zero (or non-finite) length: all samples coincide");
  for(Eigen::Index j = 0; j < T; ++j)
    if((x.col((j + 1) % T) - x.col(j)).norm() <= 1e-12 * length)
      throw Invalid_input(source, "samples " + std::to_string(j) + " and " + std::to_string((j + 1) % T) +
                                      " are repeated (consecutive samples must be distinct)");
}

CGAL_BOF_INLINE void curve_to_srv(const Srv_matrix& x, Srv_matrix& q)
{
  const Eigen::Index T = x.cols();
  q.resize(3, T);
  const double t = double(T);
  for(Eigen::Index j = 0; j < T; ++j)
  {
    const Eigen::Vector3d v = t * (x.col(j + 1 < T ? j + 1 : 0) - x.col(j));
    const double n = v.norm();
    q.col(j) = n > 0 ? Eigen::Vector3d(v / std::sqrt(n)) : Eigen::Vector3d::Zero();
  }
}

CGAL_BOF_INLINE Srv_matrix curve_to_srv(const Srv_matrix& x)
{
  Srv_matrix q;
  curve_to_srv(x, q);
  return q;
}

CGAL_BOF_INLINE Srv_matrix srv_of_closed_curve(const Closed_curve_3& c, const std::string& source)
{
  validate_closed_curve_samples(c.samples(), source);
  Srv_matrix q;
  curve_to_srv(c.samples(), q);
  normalize_srv(q);
  internal::check_finite(q, "SRV", "an SRV entry (coordinate, sample)", source);
  return q;
}

CGAL_BOF_INLINE void srv_to_curve(const Srv_matrix& q, Srv_matrix& x)
{
  const Eigen::Index T = q.cols();
  x.resize(3, T);
  x.col(0).setZero();
  const double h = 1.0 / double(T);
  for(Eigen::Index j = 1; j < T; ++j) x.col(j) = x.col(j - 1) + (h * q.col(j - 1).norm()) * q.col(j - 1);
  const Eigen::Vector3d mean = x.rowwise().mean();
  x.colwise() -= mean;
}

CGAL_BOF_INLINE Eigen::Vector3d srv_closure(const Srv_matrix& q)
{
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for(Eigen::Index j = 0; j < q.cols(); ++j) g += q.col(j).norm() * q.col(j);
  return g / double(q.cols());
}

CGAL_BOF_INLINE Srv_matrix srv_to_curve(const Srv_matrix& q)
{
  Srv_matrix x;
  srv_to_curve(q, x);
  return x;
}

CGAL_BOF_INLINE double srv_closure_residual(const Srv_matrix& q)
{
  const double n2 = srv_inner_product(q, q);
  return n2 > 0 ? srv_closure(q).norm() / n2 : 0.0;
}

CGAL_BOF_INLINE void closure_normal_fields(const Srv_matrix& q, std::array<Srv_matrix, 3>& b)
{
  const Eigen::Index T = q.cols();
  for(int a = 0; a < 3; ++a) b[std::size_t(a)].resize(3, T);
  for(Eigen::Index j = 0; j < T; ++j)
  {
    const Eigen::Vector3d qj = q.col(j);
    const double n = qj.norm();
    for(int a = 0; a < 3; ++a)
    {
      Eigen::Vector3d f = n > 0 ? Eigen::Vector3d((qj[a] / n) * qj) : Eigen::Vector3d::Zero();
      f[a] += n;
      b[std::size_t(a)].col(j) = f;
    }
  }
}

CGAL_BOF_INLINE Closure_projection_report project_to_closed_srv(Srv_matrix& q, double tolerance, int max_iterations)
{
  Closure_projection_report report;
  if(!q.allFinite()) throw Invalid_input("srv", "the SRV has non-finite entries");
  const double norm = normalize_srv(q);
  if(norm == 0) throw Invalid_input("srv", "the SRV is zero (a curve of zero length)");
  internal::check_finite(norm, "closure projection", "the norm of the SRV (entries too large for double precision)", "srv");
  const Eigen::Index T = q.cols();
  Eigen::Vector3d G = srv_closure(q);
  double residual = G.norm();
  Srv_matrix trial(3, T);
  while(residual > tolerance && report.iterations < max_iterations)
  {
    ++report.iterations;
    const double nq2 = srv_inner_product(q, q);
    const Eigen::Matrix3d J = nq2 * Eigen::Matrix3d::Identity() + (3.0 / double(T)) * (q * q.transpose());
    const Eigen::Vector3d x = J.ldlt().solve(-G);
    // Σ_a x_a b_a(j) = |q_j| x + (x · q_j) q_j / |q_j|
    double t = 1;
    bool accepted = false;
    for(int halving = 0; halving < 40 && !accepted; ++halving, t *= 0.5)
    {
      for(Eigen::Index j = 0; j < T; ++j)
      {
        const Eigen::Vector3d qj = q.col(j);
        const double n = qj.norm();
        trial.col(j) = qj + t * (n > 0 ? Eigen::Vector3d(n * x + (x.dot(qj) / n) * qj) : Eigen::Vector3d::Zero());
      }
      normalize_srv(trial);
      const Eigen::Vector3d Gt = srv_closure(trial);
      if(Gt.norm() < residual)
      {
        q = trial;
        G = Gt;
        residual = Gt.norm();
        accepted = true;
      }
    }
    if(!accepted) break; // no decrease along the Newton direction at machine precision
  }
  internal::check_finite(q, "closure projection", "an entry of the projected SRV (coordinate, sample)", "srv");
  report.residual = residual;
  report.converged = residual <= tolerance;
  return report;
}

CGAL_BOF_INLINE void project_to_tangent_space(const Srv_matrix& mu, Srv_matrix& w)
{
  std::array<Srv_matrix, 3> b;
  closure_normal_fields(mu, b);
  std::array<Srv_matrix, 4> e;
  std::size_t count = 0;
  const double scale = std::max(srv_norm(mu), 1e-300);
  auto add = [&](Srv_matrix f) {
    const double n0 = srv_norm(f);
    for(int pass = 0; pass < 2; ++pass)
      for(std::size_t i = 0; i < count; ++i) f -= srv_inner_product(f, e[i]) * e[i];
    const double n = srv_norm(f);
    if(n > 1e-10 * std::max(n0, scale)) e[count++] = f / n;
  };
  add(mu);
  for(int a = 0; a < 3; ++a) add(b[std::size_t(a)]);
  for(std::size_t i = 0; i < count; ++i) w -= srv_inner_product(w, e[i]) * e[i];
}

CGAL_BOF_INLINE double srv_angle(const Srv_matrix& q1, const Srv_matrix& q2)
{
  const double n1 = srv_norm(q1), n2 = srv_norm(q2);
  if(!(n1 > 0) || !(n2 > 0)) return 0;
  double c = srv_inner_product(q1, q2) / (n1 * n2);
  c = std::max(-1.0, std::min(1.0, c));
  double s2 = 0; // ‖q2/‖q2‖ − c q1/‖q1‖‖², without a temporary
  for(Eigen::Index j = 0; j < q1.cols(); ++j) s2 += (q2.col(j) / n2 - (c / n1) * q1.col(j)).squaredNorm();
  return std::atan2(std::sqrt(s2 / double(q1.cols())), c);
}

CGAL_BOF_INLINE Srv_matrix srv_log_map(const Srv_matrix& mu, const Srv_matrix& q)
{
  const Srv_matrix m = mu / srv_norm(mu);
  const Srv_matrix p = q / srv_norm(q);
  const double c = std::max(-1.0, std::min(1.0, srv_inner_product(m, p)));
  Srv_matrix v = p - c * m;
  const double n = srv_norm(v);
  if(n > 1e-300)
    v *= std::atan2(n, c) / n;
  else
    v.setZero();
  project_to_tangent_space(m, v);
  return v;
}

} // namespace CGAL_bof

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE void check_warp(Eigen::Index T, const std::vector<double>& gamma)
{
  if(gamma.size() != static_cast<std::size_t>(T + 1))
    throw Invalid_input("warp", "gamma must have T+1 = " + std::to_string(T + 1) + " values (got " +
                                    std::to_string(gamma.size()) + ")");
  for(std::size_t j = 0; j < gamma.size(); ++j)
    if(!std::isfinite(gamma[j]) || (j > 0 && gamma[j] < gamma[j - 1]))
      throw Invalid_input("warp", "gamma must be finite and non-decreasing");
}

CGAL_BOF_INLINE void warp_polygon(const Periodic_polygon& c, double start, const std::vector<double>& gamma,
                         Eigen::Matrix<double, 3, Eigen::Dynamic>& y)
{
  const Eigen::Index T = c.size();
  y.resize(3, T + 1);
  for(Eigen::Index j = 0; j <= T; ++j) y.col(j) = c.point(double(T) * (start + gamma[std::size_t(j)]));
}

CGAL_BOF_INLINE void open_polygon_to_srv(const Eigen::Matrix<double, 3, Eigen::Dynamic>& y, Srv_matrix& q)
{
  const Eigen::Index T = y.cols() - 1;
  q.resize(3, T);
  for(Eigen::Index j = 0; j < T; ++j)
  {
    const Eigen::Vector3d v = double(T) * (y.col(j + 1) - y.col(j));
    const double n = v.norm();
    q.col(j) = n > 0 ? Eigen::Vector3d(v / std::sqrt(n)) : Eigen::Vector3d::Zero();
  }
}

} // namespace internal
} // namespace CGAL_bof

namespace CGAL_bof {

CGAL_BOF_INLINE void warp_closed_curve(const Srv_matrix& x, double start, const std::vector<double>& gamma, Srv_matrix& out,
                              Warp_interpolation interpolation)
{
  const Eigen::Index T = x.cols();
  internal::check_warp(T, gamma);
  internal::Periodic_polygon c;
  c.set_cubic(interpolation == Warp_interpolation::CUBIC);
  c.assign_samples(x);
  Eigen::Matrix<double, 3, Eigen::Dynamic> y;
  internal::warp_polygon(c, start, gamma, y);
  out = y.leftCols(T);
}

CGAL_BOF_INLINE void warp_srv(const Srv_matrix& q, double start, const std::vector<double>& gamma, Srv_matrix& out,
                     Warp_interpolation interpolation)
{
  const Eigen::Index T = q.cols();
  internal::check_warp(T, gamma);
  internal::Periodic_polygon c;
  c.set_cubic(interpolation == Warp_interpolation::CUBIC);
  c.assign_srv(q);
  Eigen::Matrix<double, 3, Eigen::Dynamic> y;
  internal::warp_polygon(c, start, gamma, y);
  internal::open_polygon_to_srv(y, out);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_SQUARE_ROOT_VELOCITY_IMPL_H
