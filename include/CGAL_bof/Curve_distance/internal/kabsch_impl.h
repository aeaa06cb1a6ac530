// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_IMPL_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Curve_distance/internal/kabsch.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Curve_distance/internal/kabsch.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& A, bool allow_reflection)
{
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  if(!allow_reflection && U.determinant() * V.determinant() < 0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

CGAL_BOF_INLINE double best_rotation_value(const Eigen::Matrix3d& A, bool allow_reflection)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(A.transpose() * A, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& ev = es.eigenvalues(); // ascending
  const double s0 = std::sqrt(std::max(0.0, ev[0]));
  const double s1 = std::sqrt(std::max(0.0, ev[1]));
  const double s2 = std::sqrt(std::max(0.0, ev[2]));
  if(!allow_reflection && A.determinant() < 0) return s2 + s1 - s0;
  return s2 + s1 + s0;
}

CGAL_BOF_INLINE void prepare_shift_scan(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
                               const Eigen::Matrix<double, 3, Eigen::Dynamic>& w, Shift_scan_buffers& b)
{
  const Eigen::Index T = u.cols();
  b.rows1.resize(static_cast<std::size_t>(3 * T));
  b.rows2.resize(static_cast<std::size_t>(6 * T));
  for(int a = 0; a < 3; ++a)
    for(Eigen::Index j = 0; j < T; ++j)
    {
      b.rows1[static_cast<std::size_t>(a * T + j)] = u(a, j);
      b.rows2[static_cast<std::size_t>(a * 2 * T + j)] = w(a, j);
      b.rows2[static_cast<std::size_t>(a * 2 * T + T + j)] = w(a, j);
    }
}

CGAL_BOF_INLINE void scan_circular_shifts(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
                                 const Eigen::Matrix<double, 3, Eigen::Dynamic>& w, bool allow_reflection,
                                 Shift_scan_buffers& b, std::vector<double>& scores)
{
  const Eigen::Index T = u.cols();
  prepare_shift_scan(u, w, b);
  scores.resize(static_cast<std::size_t>(T));
  for(Eigen::Index k = 0; k < T; ++k)
    scores[static_cast<std::size_t>(k)] = best_rotation_value(shifted_correlation(b, T, k), allow_reflection);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_IMPL_H
