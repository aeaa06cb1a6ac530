// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_BLOCK_LANCZOS_TRAITS_H
#define CGAL_BOF_SPECTRAL_BLOCK_LANCZOS_TRAITS_H

/// \file Block_lanczos_traits.h
/// The default model of `SpectralTraits`: the smallest eigenpairs of `S φ = λ M φ` by
/// shift-invert Lanczos with a sparse Cholesky (`Eigen::SimplicialLDLT`, AMD ordering)
/// factorisation of `S − σM` — on large meshes the library's own **block** Lanczos, whose
/// triangular solves and reorthogonalisation handle a block of vectors at once.
///
/// Conventions and choices:
/// - The shift is small and **negative**, `σ = −shift_factor / trace(M)` (σ = −1e-3 for a
///   unit-area mesh by default), so that `S − σM` is positive definite and λ₁ = 0 is not at the
///   pole. `M` diagonal (the lumped mass): the standard form `A = M^{1/2} (S − σM)^{-1} M^{1/2}`,
///   whose largest eigenvalues θ give `λ = σ + 1/θ` and `φ = M^{-1/2} ψ`.
/// - By default exactly `k` pairs are computed, and the result is **certified by inertia**: with
///   τ between the k-th eigenvalue and the next Ritz value, the number of negative pivots of the
///   LDLᵀ of `S − τM` (Sylvester's law of inertia: the number of eigenvalues below τ) must equal
///   the number of computed eigenvalues below τ (`Eigensolver_report::inertia_count`). If an
///   eigenvalue was missed (e.g. a copy of a repeated eigenvalue beyond the block size), the
///   solve is repeated with `k + max(10, k/5)`, then `k + 2 max(10, k/5)` pairs, then handed to
///   `Spectra_traits`. When the k-th eigenvalue and the next are within 1e-7 relative of each
///   other τ is placed in the widest gap below them (a cluster at the end of the range is then
///   not covered). A `margin ≥ 0` computes `k + margin` pairs, certified the same way.
///   A pair is converged when `‖A ψ − θ ψ‖ ≤ tolerance · θ` (tolerance 1e-10: the eigenvalues are
///   then exact to far below 1e-8 relative). Eigenvalues ascending, eigenvectors `M`-orthonormal.
/// - From `min_block_vertices` vertices (2,000) or `min_block_pairs` wanted pairs (80) on:
///   thick-restart block Lanczos (`internal/block_lanczos.h`), blocks of `block_size` vectors
///   (4), full reorthogonalisation (the three-term step, one full block Gram–Schmidt pass, a
///   second one only when the first lost more than 1 − 1/√2 of a vector's norm), convergence
///   checked from 2.5 k basis vectors on, every k/4, a restart at `subspace_factor` k (4). The
///   Rayleigh–Ritz steps tridiagonalise the projected matrix — before any restart it is banded
///   (half-bandwidth the block size) and is reduced by Givens rotations within the band
///   (`internal/band_tridiagonalization.h`, O(b m²)), after a restart by Householder — and take
///   its eigenvalues and the last rows of its eigenvectors by implicit QR, the wanted
///   eigenvectors by inverse iteration (`internal/tridiagonal_eigen.h`; Eigen's dense solver if a
///   check fails). The dense kernels run on AVX2 when the CPU has it, with the same bits either
///   way. The start block is seeded: the result is deterministic.
/// - Below both: `Spectra_traits` with the same shift, tolerance and restarts and its margin
///   (`max(10, k/5)` unless given) — one vector at a time, the library's previous default.
///   Measured on one core (the README's speed table): at k = 100 the block method is 2× faster
///   than Spectra on 1,002-vertex meshes (over the 200 models of `shrec10_nonrigid` the eigenbasis
///   stage takes 3.0 s instead of 4.7 s on 2 threads), 2.4× at 4,002 vertices, 3× at 16,000 and
///   3.5× at 48,000; below about 80 pairs on meshes under 2,000 vertices the two take the same
///   time (k = 10–50 on 1,002 vertices) — hence the thresholds.
/// - Also `Spectra_traits` when `M` is not diagonal, when the block basis does not fit, and when
///   the block iteration does not converge or the factorisation fails;
///   `Eigensolver_report::method` says which ran and why.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Eigensolver_report.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// Shift-invert block Lanczos with thick restarts and a blocked sparse Cholesky solve (see the
/// file documentation).
///
/// \cgalModels `SpectralTraits`
class Block_lanczos_traits
{
public:
  /// Number type.
  typedef double FT;
  /// Sparse matrix type of `S` and `M`.
  typedef Eigen::SparseMatrix<double> Sparse_matrix;
  /// Dense vector type of the eigenvalues.
  typedef Eigen::VectorXd Vector;
  /// Dense matrix type of the eigenvectors (one per column).
  typedef Eigen::MatrixXd Matrix;

  /// \param shift_factor σ = −shift_factor / trace(M)
  /// \param margin extra eigenpairs computed and discarded; a negative value (the default) means
  ///        none, certified by the inertia count, with `max(10, k/5)` and twice that as retries
  ///        (and for the `Spectra_traits` fallback, its own default)
  /// \param tolerance relative residual of a converged pair (`‖Aψ − θψ‖ ≤ tolerance · θ`)
  /// \param max_restarts maximum number of thick restarts
  /// \param block_size vectors per block (1 to 16)
  /// \param subspace_factor basis size at a restart of the block method, as a multiple of the
  ///        pairs computed (at least 1.2)
  /// \param min_block_vertices, min_block_pairs problems with fewer vertices and fewer wanted
  ///        pairs than these are solved one vector at a time (`Spectra_traits`);
  ///        `min_block_vertices = 0` forces the block method whenever it fits
  explicit Block_lanczos_traits(double shift_factor = 1e-3, int margin = -1, double tolerance = 1e-10,
                                int max_restarts = 1000, int block_size = 4, double subspace_factor = 4.0,
                                std::size_t min_block_vertices = 2000, std::size_t min_block_pairs = 80)
    : m_shift_factor(shift_factor), m_margin(margin), m_tolerance(tolerance), m_max_restarts(max_restarts),
      m_block_size(block_size), m_subspace_factor(subspace_factor), m_min_block_vertices(min_block_vertices),
      m_min_block_pairs(min_block_pairs)
  {}

  /// Computes the `k` smallest eigenpairs of `S φ = λ M φ` (`S` symmetric positive semi-definite,
  /// `M` symmetric positive definite, both in full storage): ascending `values` (size `k`),
  /// `M`-orthonormal `vectors` (`n × k`). Returns `false` (with the reason in `report`) when
  /// neither the block iteration nor the fallback converged, or when `k ≥ n`.
  bool solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M, std::size_t k, Vector& values,
                                      Matrix& vectors, Eigensolver_report* report = nullptr) const;

private:
  double m_shift_factor;
  int m_margin;
  double m_tolerance;
  int m_max_restarts;
  int m_block_size;
  double m_subspace_factor;
  std::size_t m_min_block_vertices;
  std::size_t m_min_block_pairs;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/Block_lanczos_traits_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_BLOCK_LANCZOS_TRAITS_H
