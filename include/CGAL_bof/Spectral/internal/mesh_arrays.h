// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_SPECTRAL_INTERNAL_MESH_ARRAYS_H
#define CGAL_BOF_SPECTRAL_INTERNAL_MESH_ARRAYS_H

// Flat arrays (double coordinates, triangles as index triples) read once from any FaceGraph;
// the numerical kernels of the library work on them, so that they are instantiated once and not
// per mesh type.

#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

struct Mesh_arrays
{
  std::vector<std::array<double, 3>> points;   // indexed by the vertex index map
  std::vector<std::array<int, 3>> triangles;   // counter-clockwise as seen from the normal side

  std::size_t number_of_vertices() const { return points.size(); }
};

template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm, const VertexPointMap& vpm, const VertexIndexMap& vim)
{
  Mesh_arrays a;
  const std::size_t n = vertices(tm).size();
  a.points.assign(n, {0, 0, 0});
  for(auto v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= n)
      throw Invalid_input("mesh", "the vertex index map is not a numbering 0..n-1 of the vertices (a "
                                  "CGAL::Surface_mesh with removed elements needs collect_garbage())");
    const auto& p = get(vpm, v);
    a.points[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    if(!std::isfinite(a.points[i][0]) || !std::isfinite(a.points[i][1]) || !std::isfinite(a.points[i][2]))
      throw Invalid_input("mesh", "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  a.triangles.reserve(faces(tm).size());
  for(auto f : faces(tm))
  {
    auto h = halfedge(f, tm);
    std::array<int, 3> t;
    int d = 0;
    for(auto hh : CGAL::halfedges_around_face(h, tm))
    {
      if(d == 3) throw Invalid_input("mesh", "a face has more than 3 vertices; the mesh must be triangulated");
      t[d++] = static_cast<int>(get(vim, target(hh, tm)));
    }
    if(d != 3) throw Invalid_input("mesh", "a face has fewer than 3 vertices");
    // halfedges_around_face starts at target(h); keep (source(h), target(h), target(next(h))) order.
    a.triangles.push_back({t[2], t[0], t[1]});
  }
  return a;
}

template <class TriangleMesh, class NamedParameters>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  return make_mesh_arrays(tm, vpm, vim);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_SPECTRAL_INTERNAL_MESH_ARRAYS_H
