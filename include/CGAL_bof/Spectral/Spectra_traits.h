// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_SPECTRA_TRAITS_H
#define CGAL_BOF_SPECTRAL_SPECTRA_TRAITS_H

/// \file Spectra_traits.h
/// The default model of `SpectralTraits`: the smallest eigenpairs of `S φ = λ M φ` by
/// shift-invert Lanczos (Spectra 1.0) with a sparse Cholesky (`Eigen::SimplicialLDLT`, AMD
/// ordering) factorisation of `S − σM`.
///
/// Conventions and choices:
/// - The shift is small and **negative**, `σ = −shift_factor / trace(M)` (for a unit-area mesh
///   σ = −1e-3 by default), so that `S − σM` is positive definite and λ₁ = 0 is not at the pole.
/// - When `M` is diagonal (lumped mass), the problem is solved in the equivalent standard form
///   `M^{-1/2} S M^{-1/2} ψ = λ ψ`, `φ = M^{-1/2} ψ` (Euclidean Lanczos, no `M`-products in the
///   orthogonalisation); otherwise Spectra's generalised shift-invert mode with `M`-inner products.
/// - `k + margin` pairs are computed and the `k` smallest kept (margin `max(10, k/5)` by default):
///   Lanczos finds the copies of a repeated eigenvalue one after another, and a margin keeps the
///   wanted range from missing copies (e.g. on symmetric shapes). Eigenvalues are ascending,
///   eigenvectors `M`-orthonormal.
/// - Non-convergence: a retry with a Krylov space twice as large, then a retry with a shift ten
///   times larger in magnitude; if all fail, `converged == false` with the reason in the report.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Eigensolver_report.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>

namespace CGAL_bof {
namespace internal {

// Whether the off-diagonal entries of M are all zero (then the problem is solved in standard form).
CGAL_BOF_INLINE bool is_diagonal(const Eigen::SparseMatrix<double>& M);

} // namespace internal

/// \ingroup PkgCGAL_bofSpectral
/// Shift-invert Lanczos with a sparse Cholesky factorisation (see the file documentation).
///
/// \cgalModels `SpectralTraits`
class Spectra_traits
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
  /// \param tolerance relative tolerance of the Ritz values (Spectra's `tol`)
  /// \param max_restarts maximum number of Lanczos restarts per attempt
  /// \param subspace_factor Krylov subspace dimension `ncv = max(⌊subspace_factor · nev⌋ + 1, nev + 20)`,
  ///        `nev = k + margin` (2: Spectra's and ARPACK's usual `2 nev + 1`)
  explicit Spectra_traits(double shift_factor = 1e-3, int margin = -1, double tolerance = 1e-10,
                          int max_restarts = 1000, double subspace_factor = 2.0)
    : m_shift_factor(shift_factor), m_margin(margin), m_tolerance(tolerance), m_max_restarts(max_restarts),
      m_subspace_factor(subspace_factor)
  {}

  /// Computes the `k` smallest eigenpairs of `S φ = λ M φ` (`S` symmetric positive semi-definite,
  /// `M` symmetric positive definite, both in full storage): ascending `values` (size `k`),
  /// `M`-orthonormal `vectors` (`n × k`). Returns `false` (with the reason in `report`) when it
  /// did not converge after its retries, or when `k ≥ n`.
  bool solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M, std::size_t k, Vector& values,
                                      Matrix& vectors, Eigensolver_report* report = nullptr) const;

private:
  double m_shift_factor;
  int m_margin;
  double m_tolerance;
  int m_max_restarts;
  double m_subspace_factor;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/Spectra_traits_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_SPECTRA_TRAITS_H
