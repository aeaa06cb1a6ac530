// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_SIMPLIFY_TRIANGLE_MESH_H
#define CGAL_BOF_PREPARATION_SIMPLIFY_TRIANGLE_MESH_H

/// \file simplify_triangle_mesh.h
/// Optional end of stage 0 for real-resolution meshes: simplification of a prepared mesh to about
/// a target number of vertices before the spectral stage, whose cost grows faster than linearly
/// with the number of vertices (the README's per-resolution table).
///
/// The simplification is CGAL's `Surface_mesh_simplification::edge_collapse()` with its default
/// Lindstrom–Turk cost and placement (volume- and boundary-preserving), stopped when the mesh has
/// fewer than `3 × target_vertices` edges — about `target_vertices` vertices on a closed mesh
/// (E = 3V − 6 + 6g), somewhat more with a boundary. The mesh is then prepared again
/// (`prepare_triangle_mesh()`: unit area, centroid at the origin, the same rules), and the report
/// composes both scalings and translations, so that `prepared = scale_factor · (original −
/// translation)` still holds, and records the vertex count before simplification.
///
/// Off by default in the pipeline (`target_vertices` = 0): the scores of a simplified collection
/// differ from those of the original (measured in the README: `shrec10_nonrigid` at 500 vertices
/// instead of about 1,000).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Preparation/prepare_triangle_mesh.h>

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <cstddef>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofPreparation
/// Simplifies the prepared mesh `tm` to about `target_vertices` vertices if it has more, then
/// prepares it again (see the file documentation); nothing happens when `target_vertices` is 0 or
/// not below the vertex count. Returns the number of vertices removed.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` usable by `edge_collapse()` (tested with
///         `CGAL::Surface_mesh`)
/// \param tm a mesh prepared by `prepare_triangle_mesh()` or `read_triangle_mesh()`
/// \param target_vertices the vertex count to reach (0: no simplification)
/// \param report when not null, the report of the first preparation, updated (scale,
///        translation, vertices and faces, `vertices_before_simplification`)
/// \throws Invalid_input if `target_vertices` is between 1 and 99 (too few vertices for 100
///         eigenpairs and 25 levels of curves)
template <class TriangleMesh>
std::size_t simplify_triangle_mesh(TriangleMesh& tm, std::size_t target_vertices, Mesh_preparation_report* report = nullptr)
{
  if(target_vertices == 0) return 0;
  if(target_vertices < 100)
    throw Invalid_input(report ? report->source : std::string("mesh"),
                        "target_vertices must be 0 (no simplification) or at least 100 (got " +
                            std::to_string(target_vertices) + ")");
  const std::size_t before = vertices(tm).size();
  if(before <= target_vertices) return 0;
  namespace SMS = CGAL::Surface_mesh_simplification;
  SMS::Count_stop_predicate<TriangleMesh> stop(3 * target_vertices);
  SMS::edge_collapse(tm, stop);
  internal::collect_garbage_if_any(tm);
  Mesh_preparation_report second = prepare_triangle_mesh(tm);
  const std::size_t after = vertices(tm).size();
  if(report != nullptr)
  {
    // prepared = s2 (s1 (original − t1) − t2) = s1 s2 (original − (t1 + t2 / s1))
    const double s1 = report->scale_factor;
    for(int c = 0; c < 3; ++c) report->translation[c] += second.translation[c] / s1;
    report->scale_factor = s1 * second.scale_factor;
    report->vertices_before_simplification = before;
    report->vertices = second.vertices;
    report->faces = second.faces;
    report->degenerate_faces = second.degenerate_faces;
    report->boundary_edges = second.boundary_edges;
  }
  return before - after;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_PREPARATION_SIMPLIFY_TRIANGLE_MESH_H
