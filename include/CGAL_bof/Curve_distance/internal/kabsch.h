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

#include <CGAL_bof/config.h>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {

// The rotation (or, if `allow_reflection`, the orthogonal matrix) R maximising tr(R Aᵀ).
CGAL_BOF_INLINE Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& A, bool allow_reflection);

// max_R tr(R Aᵀ) over SO(3) (over O(3) if `allow_reflection`) without forming R: the singular
// values are the square roots of the eigenvalues of AᵀA (closed-form 3x3 symmetric solver).
// Absolute accuracy ~1e-8·σ₁ on σ₃, which is plenty to rank candidates.
CGAL_BOF_INLINE double best_rotation_value(const Eigen::Matrix3d& A, bool allow_reflection);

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
CGAL_BOF_INLINE void prepare_shift_scan(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
                               const Eigen::Matrix<double, 3, Eigen::Dynamic>& w, Shift_scan_buffers& b);

// scores[k] = max_R Σ_j u_j · R w_{(j+k) mod T} for every circular shift k = 0..T-1: the nine
// circular cross-correlations of the coordinates (O(T²), vectorised), then a closed-form 3x3
// singular value computation per shift. The scores are not divided by T.
CGAL_BOF_INLINE void scan_circular_shifts(const Eigen::Matrix<double, 3, Eigen::Dynamic>& u,
                                 const Eigen::Matrix<double, 3, Eigen::Dynamic>& w, bool allow_reflection,
                                 Shift_scan_buffers& b, std::vector<double>& scores);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/kabsch_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_KABSCH_H
