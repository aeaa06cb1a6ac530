// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_LEVEL_CURVES_EXTRACT_LEVEL_CURVES_H
#define CGAL_BOF_LEVEL_CURVES_EXTRACT_LEVEL_CURVES_H

/// \file extract_level_curves.h
/// Stage 4 entry point: the L levels of closed curves of a normalised mapping function.
///
/// Levels: `c_ℓ = 1 − ℓ/(L+1)`, ℓ = 1..L (L = 25 by default), for a function whose maximum (at
/// the source point) is 1 and whose minimum (at the feature points) is 0: the endpoints are
/// excluded (c = 1 is the source point alone, c = 0 are the feature points). Level 1 is the small
/// loop around the source; deeper levels split into one loop per limb.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Level_curves/Marching_triangles_extractor.h>
#include <CGAL_bof/parameters.h>

#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofLevelCurves
/// The iso-values `c_ℓ = 1 − ℓ/(L+1)`, ℓ = 1..L.
CGAL_BOF_INLINE std::vector<double> uniform_levels(std::size_t L);

/// \ingroup PkgCGAL_bofLevelCurves
/// Extracts the closed level curves of the normalised function `value_map` of `tm` at the
/// levels `uniform_levels(number_of_levels)` and writes them (`Closed_curve_3`) to `out`.
///
/// \param tm the mesh (not modified)
/// \param value_map a `ReadablePropertyMap` from vertices to a number type: the mapping function,
///        normalised to [0, 1] (`compute_mapping_function()`)
/// \param out an output iterator receiving the `Closed_curve_3` objects, level by level
/// \param np optional named parameters: those of `Marching_triangles_extractor`, plus
/// | name | description | type | default |
/// |---|---|---|---|
/// | `number_of_levels` | L | `std::size_t` | `25` |
/// | `curve_extractor` | the extractor | a model of `CurveExtractor` | `Marching_triangles_extractor(np)` |
/// | `curve_statistics` | receives what was kept and dropped | `Level_curve_statistics*` | `nullptr` |
/// | `vertex_point_map`, `vertex_index_map` | as usual | | |
template <class TriangleMesh, class VertexValueMap, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator extract_level_curves(const TriangleMesh& tm, VertexValueMap value_map, OutputIterator out,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t L = choose_parameter(get_parameter(np, internal_np::number_of_levels), std::size_t(25));
  const auto extractor = choose_parameter(get_parameter(np, internal_np::curve_extractor), Marching_triangles_extractor(np));
  return extractor(tm, value_map, uniform_levels(L), out, np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Level_curves/internal/extract_level_curves_impl.h>
#endif

#endif // CGAL_BOF_LEVEL_CURVES_EXTRACT_LEVEL_CURVES_H
