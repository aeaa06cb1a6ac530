// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_H

// Best rotation between two sets of 3-D vectors (Kabsch / orthogonal Procrustes), its optimal
// value in closed form, and the scan of all circular shifts of a 3 x T sequence.
//
// For A = Σ_j u_j w_jᵀ, the rotation maximising Σ_j u_j · (R w_j) = tr(R Aᵀ) is
// R = U diag(1, 1, s) Vᵀ with A = U Σ Vᵀ and s = sign(det(U Vᵀ)) (s = 1 when reflections are
// allowed, R is then orthogonal with det ±1). The optimal value is σ₁ + σ₂ + s σ₃.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {

// The rotation (or, if `allow_reflection`, the orthogonal matrix) R maximising tr(R Aᵀ).
inline Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& A, bool allow_reflection)
{
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  if(!allow_reflection && U.determinant() * V.determinant() < 0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

// max_R tr(R Aᵀ) over SO(3) (over O(3) if `allow_reflection`) without forming R: the singular
// values are the square roots of the eigenvalues of AᵀA (closed-form 3x3 symmetric solver).
// Absolute accuracy ~1e-8·σ₁ on σ₃, which is plenty to rank candidates.
inline double best_rotation_value(const Eigen::Matrix3d& A, bool allow_reflection)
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

// Buffers of `scan_circular_shifts` (row-major copies, so that every correlation is a
// contiguous, vectorised dot product).
struct Shift_scan_buffers
{
  std::vector<double> rows1; // 3 x T
  std::vector<double> rows2; // 3 x 2T (the sequence twice, so that shifts need no modulo)
};

// A_k = Σ_j u_j w_{(j+k) mod T}ᵀ for one shift k, from the row buffers.
inline Eigen::Matrix3d shifted_correlation(const Shift_scan_buffers& b, Eigen::Index T, Eigen::Index k)
{
  Eigen::Matrix3d A;
  for(int a = 0; a < 3; ++a)
  {
    const Eigen::Map<const Eigen::VectorXd> ua(b.rows1.data() + a * T, T);
    for(int c = 0; c < 3; ++c) A(a, c) = ua.dot(Eigen::Map<const Eigen::VectorXd>(b.rows2.data() + c * 2 * T + k, T));
  }
  return A;
}

// Fills the row buffers of `scan_circular_shifts` for the sequences u and w (3 x T each).
inline void prepare_shift_scan(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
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

// scores[k] = max_R Σ_j u_j · R w_{(j+k) mod T} for every circular shift k = 0..T-1: the nine
// circular cross-correlations of the coordinates (O(T²), vectorised), then a closed-form 3x3
// singular value computation per shift. The scores are not divided by T.
inline void scan_circular_shifts(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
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

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_H
