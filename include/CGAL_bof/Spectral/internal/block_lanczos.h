// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_H
#define CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_H

// The machinery of Block_lanczos_traits: a shift-invert operator applied to blocks of vectors,
// and thick-restart block Lanczos for the largest eigenvalues of a symmetric positive definite
// operator.
//
// Why blocks: with one vector at a time (Spectra, ARPACK) the two costs of shift-invert Lanczos
// on a mesh Laplacian are memory-bound — each triangular solve walks the whole sparse factor for
// one right-hand side, and each full reorthogonalisation is a matrix-vector product with the
// whole basis (at 50k vertices and 240 basis vectors, 55 % of the time). With b vectors at a time
// the factor and the basis are read once per b vectors (the solves and the reorthogonalisation
// become matrix-matrix work), at the price of somewhat more vectors to converge.
//
// The method (Golub & Underwood 1977 for the block recurrence; thick restart as in Wu & Simon
// 2000, "Thick-restart Lanczos method for large symmetric eigenvalue problems", SIAM J. Matrix
// Anal. Appl. 22(2); block Gram–Schmidt run twice, BCGS2, Barlow & Smoktunowicz 2013):
// - basis V (orthonormal columns), projection H = Vᵀ A V built column block by column block from
//   the Gram–Schmidt coefficients; every new block is orthogonalised against the whole basis
//   twice, with a Householder QR inside the block after each pass (full reorthogonalisation: no
//   ghost eigenvalues, no selective bookkeeping);
// - a column of a new block that the second pass finds inside the basis (a breakdown: the Krylov
//   space is invariant to working precision) is replaced by a random vector orthogonal to the
//   basis, its coupling set to zero (its true size is at the rounding level);
// - from `check_from` basis vectors on, every `check_every`, and at `subspace` vectors:
//   Rayleigh–Ritz on H (size of the basis; before any restart H is banded, half-bandwidth b,
//   and is tridiagonalised by Givens rotations within the band, band_tridiagonalization.h,
//   the rounding-level coefficients of the reorthogonalisation outside it dropped; after a
//   restart, dense Householder), residual
//   of a Ritz pair ‖A x − θ x‖ = ‖B yₗ‖ (B the coupling of the last block to the next one, yₗ the
//   Ritz vector's last block of coordinates); converged when all `wanted` largest pairs have
//   ‖A x − θ x‖ ≤ tolerance · θ; otherwise, at `subspace` vectors, restart from the p largest Ritz vectors
//   (p = wanted + min(converged, (subspace − wanted)/2), as ARPACK keeps) and the next block,
//   H = [diag(θ) Sᵀ; S ·] with S = B Yₗ.
// - the start block is a seeded pseudo-random block: results are deterministic.

#include <CGAL_bof/config.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

// Y = M^{1/2} (S − σM)^{-1} M^{1/2} X for an n × b block X (any b ≥ 1), M = diag(mass): the
// shift-invert operator of the standard form M^{-1/2} S M^{-1/2}. One sparse LDLᵀ of S − σM (AMD
// ordering); the triangular solves walk the factor once per block, the b right-hand sides of a
// row contiguous (blocks of 1, 2, 4, 8 or 16; a block of another width is padded).
class Ldlt_block_shift_invert
{
public:
  // Factorises S − σM; false when the LDLᵀ fails (the matrix is not positive definite).
  bool factorize(const Eigen::SparseMatrix<double>& S, const Eigen::VectorXd& mass, double sigma);
  Eigen::Index rows() const { return m_n; }
  void apply(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& Y) const;
  // The number of eigenvalues of S φ = λ M φ below tau (any real tau): the negative pivots of the
  // LDLᵀ of S − tau M (Sylvester's law of inertia), on the ordering and symbolic factorisation of
  // factorize(), without pivoting. −1 when that factorisation meets a zero pivot. It reuses the
  // factor's storage: the next apply() factorises S − σM again (the same bits).
  std::ptrdiff_t count_eigenvalues_below(const Eigen::SparseMatrix<double>& S, const Eigen::VectorXd& mass, double tau);

private:
  void point_at_factor() const;

  mutable Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> m_ldlt;
  Eigen::SparseMatrix<double> m_shifted; // S − σM
  mutable bool m_stale = false;
  Eigen::Index m_n = 0;
  std::vector<int> m_perm; // row i of the problem is row m_perm[i] of the factor
  // The strictly lower factor L, compressed columns (Eigen's storage, or the copies below).
  mutable const int *m_Lp = nullptr, *m_Li = nullptr;
  mutable const double* m_Lx = nullptr;
  mutable std::vector<int> m_Lp_copy, m_Li_copy;
  mutable std::vector<double> m_Lx_copy;
  Eigen::VectorXd m_sqrt_mass, m_inv_d;
  mutable std::vector<double> m_z;
};

struct Block_lanczos_options
{
  Eigen::Index wanted = 0;     // number of largest eigenpairs
  Eigen::Index block_size = 8; // b
  Eigen::Index subspace = 0;   // basis size at which a restart happens
  Eigen::Index check_from = 0; // basis size of the first convergence check (Rayleigh–Ritz)
  Eigen::Index check_every = 0; // basis vectors between two checks (at least the block size)
  double tolerance = 1e-10;    // ‖A x − θ x‖ ≤ tolerance · θ
  int max_restarts = 1000;
  std::uint64_t seed = 0;
};

struct Block_lanczos_outcome
{
  bool converged = false;
  int restarts = 0;
  std::size_t applications = 0; // vectors the operator was applied to
  std::size_t expansions = 0, second_passes = 0; // blocks added; of which orthogonalised twice
  double apply_seconds = 0, orthogonalization_seconds = 0, rayleigh_ritz_seconds = 0;
  // The largest Ritz value after the wanted ones at convergence (not converged itself), NaN when
  // the basis had no more.
  double next_ritz_value = 0;
  std::string message;
};

// The operator: Y = A X for an n × b block X (A symmetric positive definite).
typedef std::function<void(const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::MatrixXd&)> Block_operator;

// The `wanted` largest eigenpairs of A (n × n): theta descending, X (n × wanted) orthonormal
// columns. Needs subspace + 2 b ≤ n and subspace ≥ wanted + 2 b. Returns outcome.converged.
CGAL_BOF_INLINE bool block_lanczos_largest(const Block_operator& op, Eigen::Index n, const Block_lanczos_options& options,
                                           Eigen::VectorXd& theta, Eigen::MatrixXd& X, Block_lanczos_outcome& outcome);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/block_lanczos_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_INTERNAL_BLOCK_LANCZOS_H
