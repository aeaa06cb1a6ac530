// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_DENSE_EIGEN_TRAITS_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_DENSE_EIGEN_TRAITS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/Dense_eigen_traits.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/Dense_eigen_traits.h>

#include <Eigen/Eigenvalues>

namespace CGAL_bof {

CGAL_BOF_INLINE bool Dense_eigen_traits::solve_generalized_eigenproblem(
    const Sparse_matrix& S, const Sparse_matrix& M, std::size_t k, Vector& values, Matrix& vectors,
    Eigensolver_report* report) const
{
  Eigensolver_report local;
  Eigensolver_report& r = report ? *report : local;
  r = Eigensolver_report();
  r.requested = k;
  r.attempts = 1;
  const Eigen::Index n = S.rows();
  if(k == 0 || static_cast<Eigen::Index>(k) > n)
  {
    r.message = "cannot compute " + std::to_string(k) + " eigenpairs of a " + std::to_string(n) + "x" +
                std::to_string(n) + " problem";
    return false;
  }
  const Eigen::MatrixXd A = Eigen::MatrixXd(S);
  const Eigen::MatrixXd B = Eigen::MatrixXd(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(A, B);
  if(es.info() != Eigen::Success)
  {
    r.message = "the dense generalised eigensolver failed (M not positive definite?)";
    return false;
  }
  values = es.eigenvalues().head(static_cast<Eigen::Index>(k));
  vectors = es.eigenvectors().leftCols(static_cast<Eigen::Index>(k));
  r.computed = static_cast<std::size_t>(n);
  r.converged = true;
  return true;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_DENSE_EIGEN_TRAITS_IMPL_H
