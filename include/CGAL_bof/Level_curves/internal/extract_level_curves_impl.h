// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_LEVEL_CURVES_INTERNAL_EXTRACT_LEVEL_CURVES_IMPL_H
#define CGAL_BOF_LEVEL_CURVES_INTERNAL_EXTRACT_LEVEL_CURVES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Level_curves/extract_level_curves.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Level_curves/extract_level_curves.h>

namespace CGAL_bof {

CGAL_BOF_INLINE std::vector<double> uniform_levels(std::size_t L)
{
  std::vector<double> c(L);
  for(std::size_t l = 1; l <= L; ++l) c[l - 1] = 1.0 - double(l) / double(L + 1);
  return c;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_LEVEL_CURVES_INTERNAL_EXTRACT_LEVEL_CURVES_IMPL_H
