// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_LEVEL_CURVES_EXTRACT_SHAPE_CURVES_H
#define CGAL_BOF_LEVEL_CURVES_EXTRACT_SHAPE_CURVES_H

/// \file extract_shape_curves.h
/// "Describe a shape": stages 1–4 of the pipeline in one call — eigenbasis, feature points,
/// mapping function, closed level curves — forwarding one named-parameter pack to every stage.
///
/// The mesh must be a connected triangle mesh; use `read_triangle_mesh()` (stage 0 on a file) or
/// `prepare_triangle_mesh()` (stage 0 in memory) first. `extract_shape_curves_from_file()` does
/// stages 0–4 on a file. Nothing here modifies the mesh.

#include <CGAL_bof/Feature_points/detect_feature_points.h>
#include <CGAL_bof/Level_curves/extract_level_curves.h>
#include <CGAL_bof/Mapping_function/compute_mapping_function.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <boost/property_map/property_map.hpp>

#include <iterator>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofLevelCurves
/// Stages 2–4 on a mesh whose eigenbasis is known: writes the closed curves (`Closed_curve_3`) of
/// `tm` to `out`.
///
/// \param tm the mesh (not modified)
/// \param basis the eigenbasis of `tm` (same vertex index map)
/// \param out an output iterator receiving the `Closed_curve_3` objects, level by level
/// \param np optional named parameters: those of `detect_feature_points()`,
/// `compute_mapping_function()` and `extract_level_curves()`, plus the optional outputs
/// | name | description | type | default |
/// |---|---|---|---|
/// | `feature_points_output` | receives the feature points | an `OutputIterator` of `vertex_descriptor` | none |
/// | `vertex_mapping_map` | receives the normalised mapping function F/F(s) | a `WritablePropertyMap` vertex → `double` | none |
/// | `source_vertex_output` | receives the source point s | `vertex_descriptor*` | `nullptr` |
/// | `curve_statistics` | receives what was kept and dropped | `Level_curve_statistics*` | `nullptr` |
template <class TriangleMesh, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator extract_shape_curves(const TriangleMesh& tm, const Laplace_beltrami_eigenbasis& basis, OutputIterator out,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  if(basis.number_of_vertices() != vertices(tm).size())
    throw Invalid_input("mesh", "the eigenbasis does not belong to this mesh (" + std::to_string(basis.number_of_vertices()) +
                                    " rows for " + std::to_string(vertices(tm).size()) + " vertices)");
  std::vector<vertex_descriptor> features;
  detect_feature_points(tm, basis, std::back_inserter(features), np);

  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<double> mapping(vertices(tm).size(), 0.0);
  auto mapping_map = boost::make_iterator_property_map(mapping.begin(), vim);
  const vertex_descriptor source = compute_mapping_function(tm, basis, features, mapping_map, np);

  extract_level_curves(tm, mapping_map, out, np);

  // optional outputs
  if constexpr(!is_default_parameter<NamedParameters, internal_np::feature_points_output_t>::value)
  {
    auto fout = get_parameter(np, internal_np::feature_points_output);
    for(vertex_descriptor v : features) *fout++ = v;
  }
  if constexpr(!is_default_parameter<NamedParameters, internal_np::vertex_mapping_map_t>::value)
  {
    auto fmap = get_parameter(np, internal_np::vertex_mapping_map);
    for(vertex_descriptor v : vertices(tm)) put(fmap, v, mapping[static_cast<std::size_t>(get(vim, v))]);
  }
  if(vertex_descriptor* s = choose_parameter(get_parameter(np, internal_np::source_vertex_output),
                                             static_cast<vertex_descriptor*>(nullptr)))
    *s = source;
  return out;
}

/// \ingroup PkgCGAL_bofLevelCurves
/// Stages 1–4: computes the eigenbasis of `tm` (named parameters of
/// `compute_laplace_beltrami_eigenbasis()`; `number_of_eigenpairs` defaults to 100) and then the
/// closed curves as the other overload. The basis can be kept with `eigenbasis_output`
/// (`Laplace_beltrami_eigenbasis*`).
template <class TriangleMesh, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator extract_shape_curves(const TriangleMesh& tm, OutputIterator out,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Laplace_beltrami_eigenbasis basis = compute_laplace_beltrami_eigenbasis(tm, np);
  if(Laplace_beltrami_eigenbasis* keep = choose_parameter(get_parameter(np, internal_np::eigenbasis_output),
                                                          static_cast<Laplace_beltrami_eigenbasis*>(nullptr)))
    *keep = basis;
  return extract_shape_curves(tm, basis, out, np);
}

/// \ingroup PkgCGAL_bofLevelCurves
/// Stages 0–4 on a file: reads and prepares the mesh into `tm` (`read_triangle_mesh()`), then
/// `extract_shape_curves(tm, out, np)`. Errors name the file.
template <class TriangleMesh, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator extract_shape_curves_from_file(const std::string& file, TriangleMesh& tm, OutputIterator out,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  read_triangle_mesh(file, tm, np);
  try
  {
    return extract_shape_curves(tm, out, np);
  }
  catch(const Invalid_input& e)
  {
    throw Invalid_input(file, e.reason());
  }
  catch(const Numerical_error& e)
  {
    throw Numerical_error(file + ": " + e.what());
  }
}

} // namespace CGAL_bof

#endif // CGAL_BOF_LEVEL_CURVES_EXTRACT_SHAPE_CURVES_H
