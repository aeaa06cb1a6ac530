// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BASELINES_INTERNAL_SHAPEDNA_IMPL_H
#define CGAL_BOF_BASELINES_INTERNAL_SHAPEDNA_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Baselines/shapedna.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Baselines/shapedna.h>

#include <CGAL_bof/exceptions.h>

#include <string>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Eigen::VectorXd shapedna_descriptor(const Laplace_beltrami_eigenbasis& basis, std::size_t m,
                                                    Eigenvalue_normalization norm, bool reweight)
{
  if(basis.size() < m + 1)
    throw Invalid_input("ShapeDNA", "needs " + std::to_string(m + 1) + " eigenpairs, the basis has " +
                                        std::to_string(basis.size()));
  Eigen::VectorXd d(static_cast<Eigen::Index>(m));
  const double factor = norm == Eigenvalue_normalization::AREA ? basis.area()
                        : norm == Eigenvalue_normalization::FIRST_NONZERO ? 1.0 / basis.eigenvalue(1)
                                                                          : 1.0;
  for(std::size_t i = 0; i < m; ++i)
    d[static_cast<Eigen::Index>(i)] = factor * basis.eigenvalue(i + 1) / (reweight ? double(i + 2) : 1.0);
  internal::check_finite(d, "ShapeDNA", "an entry of the descriptor");
  return d;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_BASELINES_INTERNAL_SHAPEDNA_IMPL_H
