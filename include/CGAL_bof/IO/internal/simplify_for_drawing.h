// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_SIMPLIFY_FOR_DRAWING_H
#define CGAL_BOF_IO_INTERNAL_SIMPLIFY_FOR_DRAWING_H

// A mesh made small enough to be drawn in an SVG figure (the panels of write_mesh_svg_grid()):
// used by the figures of bof_benchmark (combined.svg) and of `bof query --svg`.

#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstddef>
#include <exception>
#include <utility>

namespace CGAL_bof {
namespace internal {

// Simplifies the triangle mesh `mesh` (a CGAL::Surface_mesh) by edge collapse (Lindstrom-Turk) to
// about `max_faces` faces; leaves it as it is if it has no more faces, is not a triangle mesh, or
// the simplification fails (a figure shows the full mesh rather than nothing).
template <class SurfaceMesh>
void simplify_for_drawing(SurfaceMesh& mesh, std::size_t max_faces)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  if(mesh.number_of_faces() <= max_faces || !CGAL::is_triangle_mesh(mesh)) return;
  SurfaceMesh copy = mesh;
  try
  {
    SMS::Count_stop_predicate<SurfaceMesh> stop(max_faces * 3 / 2); // the edges of a closed mesh of max_faces triangles
    SMS::edge_collapse(copy, stop);
    copy.collect_garbage();
    if(copy.number_of_faces() > 0) mesh = std::move(copy);
  }
  catch(const std::exception&)
  {
  }
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_IO_INTERNAL_SIMPLIFY_FOR_DRAWING_H
