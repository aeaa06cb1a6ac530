// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_MAPPING_FUNCTION_INTERNAL_COMPUTE_MAPPING_FUNCTION_IMPL_H
#define CGAL_BOF_MAPPING_FUNCTION_INTERNAL_COMPUTE_MAPPING_FUNCTION_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Mapping_function/compute_mapping_function.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Mapping_function/compute_mapping_function.h>

#include <cmath>
#include <limits>
#include <string>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::size_t aggregate_feature_distances(const Spectral_embedding& e, Eigen::Index n,
                                                        const std::vector<std::size_t>& features, bool minimum,
                                                        Eigen::VectorXd& values)
{
  values.setConstant(n, minimum ? std::numeric_limits<double>::infinity() : 0.0);
  Eigen::VectorXd d;
  for(std::size_t f : features)
  {
    if(f >= static_cast<std::size_t>(n)) throw Invalid_input("mesh", "a feature point is not a vertex row of the basis");
    e.distances_from(f, d);
    // Checked before the min/max, which would hide a NaN.
    if(!d.allFinite())
      internal::check_finite(d, "mapping function",
                             "the spectral distance to feature point (vertex row " + std::to_string(f) + ")", "mesh");
    if(minimum) values = values.cwiseMin(d);
    else values = values.cwiseMax(d);
  }
  Eigen::Index s = 0;
  const double top = values.maxCoeff(&s);
  if(!(top > 0) || !std::isfinite(top))
    throw Invalid_input("mesh", "the mapping function is constant (zero everywhere): no level curve can be extracted");
  values /= top;
  return static_cast<std::size_t>(s);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_MAPPING_FUNCTION_INTERNAL_COMPUTE_MAPPING_FUNCTION_IMPL_H
