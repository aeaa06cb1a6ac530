// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_H
#define CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_H

// Continuous refinement of a warp found by the dynamic programme.
//
// The DP puts the vertices of γ on the integer grid, so the warp it finds is off by up to about
// half a sample, and its start point is the discrete seed. This step moves the T warp nodes
// continuously: unknowns g_0..g_{T−1} (positions on the moving polygon, in index units,
// g_T = g_0 + T, i.e. a circle diffeomorphism including the start point), warped samples
// y_j = c(g_j), warped SRV q*_j = Q(T (y_{j+1} − y_j)), Q(v) = v/√|v|. Levenberg–Marquardt on the
// residual r_j = q*_j − ‖q*‖ Rᵀ q1_j (each r_j depends on g_j and g_{j+1}, so JᵀJ is cyclic
// tridiagonal and a step costs O(T) with a bordered LDLᵀ), jointly with a rotation increment, a
// step being accepted only if it increases the quantity the distance reports,
// <q1, R q*>/‖q*‖, and keeps the nodes increasing (g_{j+1} − g_j ≥ 1e-3 samples). After each
// accepted step the rotation is re-solved exactly (Kabsch) if that is better.
// With linear interpolation c is piecewise linear and the objective has kinks where a node
// crosses a sample; with the Catmull–Rom cubic it is C¹. The quadratic model is local either
// way; the acceptance test handles that. This is a local method: the DP provides the basin.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Curve_distance/internal/kabsch.h>
#include <CGAL_bof/Curve_distance/internal/periodic_polygon.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_bof {
namespace internal {

struct Warp_refinement_buffers
{
  Eigen::Matrix<double, 3, Eigen::Dynamic> y, q, q_trial, target, target_trial, edges;
  Eigen::Matrix<double, Eigen::Dynamic, 3> B, X;
  std::vector<double> g_trial, diag, off, grad, delta, damped, rhs, col, sol, D, lsub, last, z;
};

// Factors a symmetric positive definite cyclic tridiagonal A of size T ≥ 3 (diag[j] = A(j,j),
// off[j] = A(j, j+1 mod T), off[T-1] = A(T-1, 0)) by a bordered LDLᵀ, O(T), into b.D, b.lsub,
// b.last; then solve_factored_cyclic_tridiagonal() solves A x = rhs with it, O(T) per right-hand
// side (one LM attempt solves four: the node moves and the three rotation columns).
CGAL_BOF_INLINE void factor_cyclic_tridiagonal(const std::vector<double>& diag, const std::vector<double>& off,
                                               Warp_refinement_buffers& b);
CGAL_BOF_INLINE void solve_factored_cyclic_tridiagonal(const std::vector<double>& rhs, std::vector<double>& x,
                                                       Warp_refinement_buffers& b);
// The same for four right-hand sides rhs[c] (T values each) into x[c], bit for bit the values of
// four calls of solve_factored_cyclic_tridiagonal().
CGAL_BOF_INLINE void solve_factored_cyclic_tridiagonal_4(const double* const rhs[4], double* const x[4], Warp_refinement_buffers& b);

// y_j = c(g_j), j = 0..T (g has T+1 entries), and the SRV of y into q.
CGAL_BOF_INLINE void warped_srv(const Periodic_polygon& c, const std::vector<double>& g,
                       Eigen::Matrix<double, 3, Eigen::Dynamic>& y, Eigen::Matrix<double, 3, Eigen::Dynamic>& q);

// <target, q>/‖q‖ with the (1/T) inner product.
CGAL_BOF_INLINE double normalized_inner_product(const Eigen::Matrix<double, 3, Eigen::Dynamic>& target,
                                       const Eigen::Matrix<double, 3, Eigen::Dynamic>& q);

// Refines the nodes g (T+1 values, g[T] = g[0] + T, increasing) and the rotation R so as to
// maximise <q1, R q*(g)>/‖q*(g)‖ (q1 of unit norm). On return q_out = R q*(g)/‖q*(g)‖ and the
// value is returned. At most `max_iterations` accepted steps; stops earlier when an accepted step
// decreases the angle arccos(value) by less than `relative_tolerance` of itself (for dissimilar
// curves the residual is large and Gauss–Newton converges only linearly: the tail is not worth it).
//
// One step: with p_j = Rᵀ q1_j and ρ = ‖q*‖, the residual r_j = q*_j − ρ p_j is linearised in the
// node moves δg and in a rotation increment ω (R ← R exp([ω]×), so ∂r_j/∂ω = −ρ [p_j]×); the
// damped normal equations [A B; Bᵀ C] (A cyclic tridiagonal) are solved by a Schur complement
// on the 3 × 3 block. Optimising the rotation jointly matters: for near-circular curves a
// rotation about the normal and a shift of the start point are almost the same motion, and
// alternating between them converges slowly.
CGAL_BOF_INLINE double refine_warp(const Eigen::Matrix<double, 3, Eigen::Dynamic>& q1, const Periodic_polygon& c,
                          std::vector<double>& g, Eigen::Matrix3d& R, bool allow_reflection, int max_iterations,
                          Warp_refinement_buffers& b, Eigen::Matrix<double, 3, Eigen::Dynamic>& q_out,
                          double relative_tolerance = 1e-3);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Curve_distance/internal/warp_refinement_impl.h>
#endif

#endif // CGAL_BOF_CURVE_DISTANCE_INTERNAL_WARP_REFINEMENT_H
