// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_INTERNAL_PREPARE_TRIANGLE_MESH_IMPL_H
#define CGAL_BOF_PREPARATION_INTERNAL_PREPARE_TRIANGLE_MESH_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Preparation/prepare_triangle_mesh.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Preparation/prepare_triangle_mesh.h>

#include <cmath>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE std::string Mesh_preparation_report::summary() const
{
  std::ostringstream s;
  auto item = [&s](std::size_t n, const char* what) {
    if(n != 0) s << (s.tellp() > 0 ? "; " : "") << n << ' ' << what;
  };
  item(polygons_triangulated, "polygons triangulated");
  item(invalid_polygons_removed, "invalid or duplicate polygons removed");
  item(duplicate_points_merged, "duplicate points merged");
  item(polygons_reoriented, "polygons reoriented consistently");
  item(non_manifold_points_duplicated, "points duplicated to make the mesh manifold");
  item(isolated_vertices_removed, "isolated vertices removed");
  if(components_dropped != 0)
    s << (s.tellp() > 0 ? "; " : "") << components_dropped << " of " << components
      << " components dropped (" << faces_dropped << " faces)";
  if(orientation_reversed) s << (s.tellp() > 0 ? "; " : "") << "orientation reversed";
  item(degenerate_faces, "zero-area faces");
  item(boundary_edges, "boundary edges");
  if(vertices_before_simplification != 0)
    s << (s.tellp() > 0 ? "; " : "") << "simplified from " << vertices_before_simplification << " to " << vertices
      << " vertices";
  return s.str();
}

namespace internal {

CGAL_BOF_INLINE void check_edge_to_area_ratio(const std::string& input_name, double longest, double area)
{
  const double ratio = longest / std::sqrt(area);
  if(!(ratio <= max_edge_to_sqrt_area))
  {
    std::ostringstream s;
    s << "degenerate mesh: its longest edge is " << ratio << " times the square root of its area (more than "
      << max_edge_to_sqrt_area << "), too thin a sliver for double precision";
    throw Invalid_input(input_name, s.str());
  }
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_PREPARATION_INTERNAL_PREPARE_TRIANGLE_MESH_IMPL_H
