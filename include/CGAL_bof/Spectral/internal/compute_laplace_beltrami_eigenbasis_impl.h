// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_IMPL_H
#define CGAL_BOF_SPECTRAL_INTERNAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE void prepare_eigenproblem(std::size_t n, std::size_t k, double area, bool normalize,
                                          Eigen::SparseMatrix<double>& M, const std::string& source)
{
  if(k + 1 > n)
    throw Invalid_input(source, "cannot compute " + std::to_string(k) + " eigenpairs of a mesh with " +
                                    std::to_string(n) + " vertices (at least k+1 vertices are needed)");
  if(!(area > 0) || !std::isfinite(area)) throw Invalid_input(source, "the mesh has zero or non-finite area");
  // Solving on M/A gives λ·A and φ·√A directly: the unit-area problem.
  const double a = normalize ? area : 1.0;
  if(normalize) M /= a;
}

CGAL_BOF_INLINE Laplace_beltrami_eigenbasis make_eigenbasis(bool solved, const Eigen::VectorXd& values,
                                                            const Eigen::MatrixXd& vectors,
                                                            const Eigen::SparseMatrix<double>& M, double area,
                                                            bool normalize, const Eigensolver_report& report,
                                                            const std::string& source)
{
  if(!solved)
    throw Numerical_error(source + ": the eigensolver failed after " + std::to_string(report.attempts) +
                          " attempt(s): " + report.message);
  if(!values.allFinite() || !vectors.allFinite())
    throw Numerical_error(source + ": the eigensolver returned non-finite values");
  if(values.size() > 1 && !(values[1] > 1e-10 * std::abs(values[values.size() - 1])))
    throw Numerical_error(source + ": the second eigenvalue is zero: the mesh is not connected "
                                   "(prepare it with prepare_triangle_mesh(), which keeps the largest component)");
  Eigen::VectorXd mass(M.rows());
  mass.setZero();
  for(Eigen::Index c = 0; c < M.outerSize(); ++c)
    for(Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it) mass[it.row()] += it.value();
  Laplace_beltrami_eigenbasis basis(values, vectors, mass, normalize ? 1.0 / std::sqrt(area) : 1.0);
  basis.set_solver_report(report);
  return basis;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_COMPUTE_LAPLACE_BELTRAMI_EIGENBASIS_IMPL_H
