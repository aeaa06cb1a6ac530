// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_DENSE_EIGEN_TRAITS_H
#define CGAL_BOF_SPECTRAL_DENSE_EIGEN_TRAITS_H

/// \file Dense_eigen_traits.h
/// A model of `SpectralTraits` that solves the full dense problem with
/// `Eigen::GeneralizedSelfAdjointEigenSolver` (O(n³) time, O(n²) memory): a reference for tests
/// and a solver for very small meshes (a few thousand vertices at most).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/Eigensolver_report.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofSpectral
/// Dense generalised symmetric eigensolver (all eigenpairs, truncated to the `k` smallest).
///
/// \cgalModels `SpectralTraits`
class Dense_eigen_traits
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

  /// Same contract as `Spectra_traits::solve_generalized_eigenproblem()`.
  bool solve_generalized_eigenproblem(const Sparse_matrix& S, const Sparse_matrix& M, std::size_t k, Vector& values,
                                      Matrix& vectors, Eigensolver_report* report = nullptr) const;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Spectral/internal/Dense_eigen_traits_impl.h>
#endif

#endif // CGAL_BOF_SPECTRAL_DENSE_EIGEN_TRAITS_H
