// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_DESCRIBE_SHAPE_H
#define CGAL_BOF_INDEX_DESCRIBE_SHAPE_H

/// \file describe_shape.h
/// Stages 1–4 of one model, independent of every other model: the eigenbasis, the feature points,
/// the mapping function and the closed curves, gathered in a `Shape_description`
/// (DESIGN §7, "describe"). `describe_shape()` takes a prepared triangle mesh (any
/// `FaceListGraph`); `describe_shape_file()` reads and prepares a mesh file first.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Index/Description_options.h>
#include <CGAL_bof/Index/Shape_description.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Preparation/simplify_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <filesystem>
#include <iterator>
#include <string>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// Describes a prepared triangle mesh (`prepare_triangle_mesh()`: one closed or bounded
/// 2-manifold component, unit area).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param tm the mesh (not modified)
/// \param name the name of the model
/// \param np optional named parameters: those of `compute_laplace_beltrami_eigenbasis()` and of
///        `extract_shape_curves()` (defaults: k = 100 eigenpairs, 25 levels, 100 samples per curve)
/// \throws Invalid_input, Numerical_error as the stages do; the message names the model
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Shape_description describe_shape(const TriangleMesh& tm, const std::string& name,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Shape_description d;
  d.name = name;
  try
  {
    d.basis = compute_laplace_beltrami_eigenbasis(tm, np);
    std::vector<vertex_descriptor> features;
    // the caller's parameters with two outputs in front of them
    typedef Named_function_parameters<Level_curve_statistics*, internal_np::curve_statistics_t, NamedParameters> With_statistics;
    typedef std::back_insert_iterator<std::vector<vertex_descriptor>> Feature_output;
    const Named_function_parameters<Feature_output, internal_np::feature_points_output_t, With_statistics> curve_np(
        std::back_inserter(features), With_statistics(&d.curve_statistics, np));
    extract_shape_curves(tm, d.basis, std::back_inserter(d.curves), curve_np);
    d.number_of_feature_points = features.size();
  }
  catch(const Invalid_input& e)
  {
    throw Invalid_input(name, e.what());
  }
  catch(const Numerical_error& e)
  {
    throw Numerical_error(name + ": " + e.what());
  }
  return d;
}

/// \ingroup PkgCGAL_bofIndex
/// Reads `file` (OFF, OBJ, PLY, STL) into a `CGAL::Surface_mesh`, prepares it
/// (`read_triangle_mesh()`) and describes it. The name of the description is the file's stem.
///
/// \param file the mesh file
/// \param np optional named parameters: those of `read_triangle_mesh()` and `describe_shape()`, and
/// | name | description | type | default |
/// |---|---|---|---|
/// | `target_vertices` | simplify the prepared mesh to about this many vertices first (`simplify_triangle_mesh()`; 0: as read) | `std::size_t` | `0` |
/// \throws Invalid_input naming the file and the reason (unreadable, unusable mesh); Numerical_error
template <class NamedParameters>
Shape_description describe_shape_file(const std::string& file, const NamedParameters& np)
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
  Mesh mesh;
  Mesh_preparation_report report = read_triangle_mesh(file, mesh, np);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  simplify_triangle_mesh(mesh, choose_parameter(get_parameter(np, internal_np::target_vertices), std::size_t(0)), &report);
  Shape_description d = describe_shape(mesh, file, np);
  d.name = std::filesystem::path(file).stem().string();
  d.preparation = report;
  return d;
}

/// \ingroup PkgCGAL_bofIndex
/// `describe_shape_file()` with the default parameters (compiled once in the library's
/// compiled mode).
CGAL_BOF_INLINE Shape_description describe_shape_file(const std::string& file);

/// \ingroup PkgCGAL_bofIndex
/// `describe_shape_file()` with the options of an index (`Shape_index::description_options()`),
/// compiled once in the library's compiled mode: how `bof` describes the meshes it indexes, adds
/// and queries.
CGAL_BOF_INLINE Shape_description describe_shape_file(const std::string& file, const Description_options& options);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Index/internal/describe_shape_impl.h>
#endif

#endif // CGAL_BOF_INDEX_DESCRIBE_SHAPE_H
