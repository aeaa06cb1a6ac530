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
/// - `k + margin` pairs are computed and the `k` smallest kept (margin `max(10, k/5)` by
///   default, as `Spectra_traits`: the copies of a repeated eigenvalue at the end of the wanted
///   range are not missed);
///   a pair is converged when `‖A ψ − θ ψ‖ ≤ tolerance · θ` (tolerance 1e-10: the eigenvalues are
///   then exact to far below 1e-8 relative). Eigenvalues ascending, eigenvectors `M`-orthonormal.
/// - From `min_block_vertices` vertices (5,000 by default): thick-restart block Lanczos
///   (`internal/block_lanczos.h`), blocks of `block_size` vectors (4), full reorthogonalisation
///   (the three-term step, one full block Gram–Schmidt pass, a second one only when the first
///   lost more than 1 − 1/√2 of a vector's norm), convergence checked from 2.5 (k + margin) basis
///   vectors on, every (k + margin)/4, a restart at `subspace_factor` (k + margin) (4). The dense
///   kernels run on AVX2 when the CPU has it, with the same bits either way. The start block is
///   seeded: the result is deterministic.
/// - Below it: `Spectra_traits` with the same shift, margin, tolerance and restarts — one vector
///   at a time, bit for bit the library's previous default. A block Krylov space needs more
///   vectors than a single-vector one (k = 100: 364 instead of 303), and on small meshes the
///   single-vector orthogonalisation runs from the cache: measured on one core (portable build,
///   Loop/√3-refined SHREC meshes, k = 100), block / single-vector time is about 2 at 1,002
///   vertices, 1 at 4,002, and the block method is 1.6× faster at 16,000 vertices, 2.4× at
///   48,000 (the README's speed table).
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
  /// \param margin extra eigenpairs computed and discarded; a negative value means `max(10, k/5)`
  /// \param tolerance relative residual of a converged pair (`‖Aψ − θψ‖ ≤ tolerance · θ`)
  /// \param max_restarts maximum number of thick restarts
  /// \param block_size vectors per block (1 to 16)
  /// \param subspace_factor basis size at a restart of the block method, as a multiple of
  ///        `k + margin` (at least 1.2)
  /// \param min_block_vertices meshes with fewer vertices are solved one vector at a time
  ///        (`Spectra_traits`); 0 forces the block method whenever it fits
  explicit Block_lanczos_traits(double shift_factor = 1e-3, int margin = -1, double tolerance = 1e-10,
                                int max_restarts = 1000, int block_size = 4, double subspace_factor = 4.0,
                                std::size_t min_block_vertices = 5000)
    : m_shift_factor(shift_factor), m_margin(margin), m_tolerance(tolerance), m_max_restarts(max_restarts),
      m_block_size(block_size), m_subspace_factor(subspace_factor), m_min_block_vertices(min_block_vertices)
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
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/Block_lanczos_traits_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_BLOCK_LANCZOS_TRAITS_H
