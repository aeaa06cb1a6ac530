// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_FILL_HOLES_H
#define CGAL_BOF_PREPARATION_FILL_HOLES_H

/// \file fill_holes.h
/// Optional stage 0 step for partial models: closes every boundary loop of a triangle mesh with
/// a patch, so that the later stages see a closed surface again.
///
/// Why: a cut leaves a boundary, and at a boundary the Laplacian has Neumann conditions: the
/// heat kernel signature of a vertex near the cut is not that of the same vertex on the complete
/// model, and the whole spectrum shifts. Closed, the partial model's spectral descriptors (HKS,
/// ShapeDNA) come much closer to the complete model's (measured: doc/preparation.md).
/// The closed curves are better computed on the cut mesh, whose boundary the mapping function
/// treats as an extremity (`boundary_extremity_min_edges` of `compute_mapping_function()`): on the
/// filled mesh the short, blunt cap is no extremity, and the model is described as one that lost
/// the limb altogether.
///
/// Each loop is filled with `CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole()`
/// (minimum-weight triangulation, refined to the density of the boundary edges, faired for
/// tangent continuity with the surface), or `triangulate_and_refine_hole()` when fairing is
/// switched off. Fairing solves a sparse linear system; when it fails the refined patch is kept
/// and the failure is counted. The patch is an approximation: its area is not the area that was
/// removed, and nothing is known about the removed part's shape beyond its rim.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <cstddef>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofPreparation
/// What `fill_holes()` found and changed.
struct Hole_filling_report
{
  /// Boundary loops found.
  std::size_t holes_found = 0;
  /// Loops closed with a patch.
  std::size_t holes_filled = 0;
  /// Loops left open: longer than `maximum_hole_edges`, or the triangulation of the loop failed.
  std::size_t holes_left_open = 0;
  /// Loops whose patch was triangulated and refined but not faired (the fairing system failed).
  std::size_t fairing_failures = 0;
  /// Faces and vertices added by the patches.
  std::size_t faces_added = 0, vertices_added = 0;
  /** \var vertices_added
      Vertices added inside the patches. */

  /// One line ("" when the mesh had no boundary).
  std::string summary() const;
};

/// \ingroup PkgCGAL_bofPreparation
/// Fills the holes (boundary loops) of a triangle mesh, see the file documentation. Call it on a
/// partial model before `prepare_triangle_mesh()` (which then rescales the closed mesh to unit
/// area); a closed mesh is left unchanged.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \param tm a triangle mesh, modified in place
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `fair_holes` | fair the patches (tangent continuity) after refining them | `bool` | `true` |
/// | `maximum_hole_edges` | loops with more edges are left open (0: no limit) | `std::size_t` | `0` |
/// | `vertex_point_map` | the positions (CGAL's tag) | a `ReadWritePropertyMap` | `get(CGAL::vertex_point, tm)` |
/// \returns what was filled
/// \throws Invalid_input if `tm` is not a triangle mesh
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Hole_filling_report fill_holes(TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type VPM;

  const bool fair = choose_parameter(get_parameter(np, internal_np::fair_holes), true);
  const std::size_t max_edges = choose_parameter(get_parameter(np, internal_np::maximum_hole_edges), std::size_t(0));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, tm));

  Hole_filling_report report;
  if(faces(tm).empty()) return report;
  if(!CGAL::is_triangle_mesh(tm)) throw Invalid_input("mesh", "fill_holes() needs a triangle mesh");

  // One border halfedge per loop, collected before any patch changes the halfedge set.
  std::vector<halfedge_descriptor> loops;
  PMP::extract_boundary_cycles(tm, std::back_inserter(loops));
  report.holes_found = loops.size();

  std::vector<face_descriptor> patch_faces;
  std::vector<vertex_descriptor> patch_vertices;
  for(std::size_t i = 0; i < loops.size(); ++i)
  {
    const auto rim = CGAL::halfedges_around_face(loops[i], tm);
    if(max_edges != 0 && static_cast<std::size_t>(std::distance(rim.begin(), rim.end())) > max_edges)
    {
      ++report.holes_left_open;
      continue;
    }
    patch_faces.clear();
    patch_vertices.clear();
    if(fair)
    {
      const bool faired = std::get<0>(PMP::triangulate_refine_and_fair_hole(
          tm, loops[i], std::back_inserter(patch_faces), std::back_inserter(patch_vertices),
          CGAL::parameters::vertex_point_map(vpm)));
      if(!faired && !patch_faces.empty()) ++report.fairing_failures;
    }
    else
      PMP::triangulate_and_refine_hole(tm, loops[i], std::back_inserter(patch_faces), std::back_inserter(patch_vertices),
                                       CGAL::parameters::vertex_point_map(vpm));
    if(patch_faces.empty()) ++report.holes_left_open;
    else ++report.holes_filled;
    report.faces_added += patch_faces.size();
    report.vertices_added += patch_vertices.size();
  }
  return report;
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Preparation/internal/fill_holes_impl.h>
#endif

#endif // CGAL_BOF_PREPARATION_FILL_HOLES_H
