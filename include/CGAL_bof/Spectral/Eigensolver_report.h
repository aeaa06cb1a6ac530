// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_EIGENSOLVER_REPORT_H
#define CGAL_BOF_SPECTRAL_EIGENSOLVER_REPORT_H

/// \file Eigensolver_report.h
/// What a model of `SpectralTraits` reports about one generalised eigensolve.

#include <cstddef>
#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// Outcome of one call of `SpectralTraits::solve_generalized_eigenproblem()`.
struct Eigensolver_report
{
  /// `true` when the requested eigenpairs were computed to the tolerance.
  bool converged = false;
  /// Eigenpairs requested by the caller, and computed internally (requested + margin).
  std::size_t requested = 0, computed = 0;
  /** \var computed
      Eigenpairs computed internally (requested + margin). */
  /// Attempts made (1 when the first attempt converged; retries enlarge the Krylov space, then
  /// change the shift).
  std::size_t attempts = 0;
  /// Restarts and operator applications (linear solves) of the successful attempt.
  std::size_t iterations = 0, operations = 0;
  /** \var operations
      Operator applications (linear solves) of the successful attempt. */
  /// Krylov subspace dimension and shift of the successful (or last) attempt.
  std::size_t subspace_dimension = 0;
  /** The shift σ of the successful (or last) attempt. */
  double shift = 0;
  /// Empty on success, else why the solve failed.
  std::string message;
  /// The method that produced the result (e.g. "block Lanczos", or the fallback and why).
  std::string method;
  /// Vectors per block of a block method (0 otherwise).
  std::size_t block_size = 0;
  /// Blocks added to the basis by a block method, and how many of them needed a second
  /// Gram–Schmidt pass.
  std::size_t expansions = 0;
  /** \var second_passes
      Blocks that needed a second Gram–Schmidt pass. */
  std::size_t second_passes = 0;
  /// Wall-clock seconds: the whole solve, and the parts a shift-invert method measures — the
  /// sparse factorisation, the operator applications (triangular solves), the reorthogonalisation
  /// of new vectors against the basis, the Rayleigh–Ritz steps and restarts (0 when not measured).
  double total_seconds = 0;
  /** \var factorization_seconds
      Seconds of the sparse factorisation(s). */
  double factorization_seconds = 0;
  /** Seconds of the operator applications (triangular solves). */
  double solve_seconds = 0;
  /** Seconds of the reorthogonalisation. */
  double orthogonalization_seconds = 0;
  /** Seconds of the Rayleigh–Ritz steps and restarts. */
  double rayleigh_ritz_seconds = 0;
  /// The inertia check of a method that makes one: the number of eigenvalues of the pencil
  /// below `inertia_threshold` τ, the negative pivots of the LDLᵀ of `S − τM` (Sylvester's law
  /// of inertia; −1 when not checked). The result has as many eigenvalues below τ.
  std::ptrdiff_t inertia_count = -1;
  /** The threshold τ of the inertia check. */
  double inertia_threshold = 0;
  /** Seconds of the inertia check (a numeric factorisation). */
  double inertia_seconds = 0;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_EIGENSOLVER_REPORT_H
