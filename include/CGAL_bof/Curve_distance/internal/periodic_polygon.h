// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_PERIODIC_POLYGON_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_PERIODIC_POLYGON_H

// The samples x_0..x_{T-1} of a closed curve seen as a periodic curve c(g) of a real parameter g
// in *index units* (sample m at g = m, one period = T), interpolated either linearly (the closed
// polygon) or by the uniform Catmull–Rom cubic (C¹, interpolating, local: tangent
// (x_{m+1} − x_{m−1})/2 at sample m; third-order accurate for smooth curves). The curve of an SRV
// that does not close (x_T = x_0 + G, G ≠ 0) is extended quasi-periodically,
// c(g + T) = c(g) + G, so that a warp keeps the closure defect G unchanged (and a closed curve
// closed).

#include <Eigen/Core>

#include <cmath>

namespace CGAL_bof {
namespace internal {

class Periodic_polygon
{
public:
  typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Matrix;

  // Cubic (Catmull–Rom) instead of linear interpolation.
  void set_cubic(bool cubic) { m_cubic = cubic; }
  bool is_cubic() const { return m_cubic; }

  // The polygon of the samples `x` (3 x T), closed (G = 0).
  void assign_samples(const Matrix& x)
  {
    const Eigen::Index T = x.cols();
    m_x.resize(3, T + 1);
    m_x.leftCols(T) = x;
    m_x.col(T) = x.col(0);
    m_gap.setZero();
  }

  // The polygon x_0 = 0, x_j = (1/T) Σ_{m<j} q_m |q_m| of an SRV q (3 x T); G = x_T − x_0.
  void assign_srv(const Matrix& q)
  {
    const Eigen::Index T = q.cols();
    m_x.resize(3, T + 1);
    m_x.col(0).setZero();
    const double h = 1.0 / double(T);
    for(Eigen::Index j = 0; j < T; ++j) m_x.col(j + 1) = m_x.col(j) + (h * q.col(j).norm()) * q.col(j);
    m_gap = m_x.col(T);
  }

  Eigen::Index size() const { return m_x.cols() - 1; }
  const Eigen::Vector3d& gap() const { return m_gap; }
  // Vertices x_0..x_T (x_T = x_0 + G).
  const Eigen::Matrix<double, 3, Eigen::Dynamic>& vertices() const { return m_x; }

  // Splits g into a period count n, an edge m in [0, T) and a fraction f in [0, 1].
  void locate(double g, double& n, Eigen::Index& m, double& f) const
  {
    const double T = double(size());
    n = std::floor(g / T);
    const double h = g - n * T;
    double fm = std::floor(h);
    if(fm > T - 1) fm = T - 1; // h == T after rounding
    if(fm < 0) fm = 0;
    m = static_cast<Eigen::Index>(fm);
    f = h - fm;
  }

  // c(g).
  Eigen::Vector3d point(double g) const
  {
    double n, f;
    Eigen::Index m;
    locate(g, n, m, f);
    if(!m_cubic) return (1 - f) * m_x.col(m) + f * m_x.col(m + 1) + n * m_gap;
    const double f2 = f * f, f3 = f2 * f;
    const Eigen::Vector3d t0 = 0.5 * (m_x.col(m + 1) - vertex(m - 1));
    const Eigen::Vector3d t1 = 0.5 * (vertex(m + 2) - m_x.col(m));
    return (2 * f3 - 3 * f2 + 1) * m_x.col(m) + (f3 - 2 * f2 + f) * t0 + (-2 * f3 + 3 * f2) * m_x.col(m + 1) +
           (f3 - f2) * t1 + n * m_gap;
  }

  // The derivative dc/dg at g (linear: the edge starting at floor(g)).
  Eigen::Vector3d edge(double g) const
  {
    double n, f;
    Eigen::Index m;
    locate(g, n, m, f);
    if(!m_cubic) return m_x.col(m + 1) - m_x.col(m);
    const double f2 = f * f;
    const Eigen::Vector3d t0 = 0.5 * (m_x.col(m + 1) - vertex(m - 1));
    const Eigen::Vector3d t1 = 0.5 * (vertex(m + 2) - m_x.col(m));
    return (6 * f2 - 6 * f) * m_x.col(m) + (3 * f2 - 4 * f + 1) * t0 + (-6 * f2 + 6 * f) * m_x.col(m + 1) +
           (3 * f2 - 2 * f) * t1;
  }

private:
  // x_m for m in [−1, T+1] (quasi-periodic).
  Eigen::Vector3d vertex(Eigen::Index m) const
  {
    const Eigen::Index T = size();
    if(m < 0) return m_x.col(m + T) - m_gap;
    if(m > T) return m_x.col(m - T) + m_gap;
    return m_x.col(m);
  }

  bool m_cubic = false;
  Eigen::Matrix<double, 3, Eigen::Dynamic> m_x;
  Eigen::Vector3d m_gap = Eigen::Vector3d::Zero();
};

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_PERIODIC_POLYGON_H
