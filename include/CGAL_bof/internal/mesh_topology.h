// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_MESH_TOPOLOGY_H
#define CGAL_BOF_INTERNAL_MESH_TOPOLOGY_H

// Index-based adjacency of a triangle mesh given as Mesh_arrays: vertex 1-rings (CSR), edges with
// their one or two incident faces, and ring neighbourhoods. Built once per mesh; the feature-point
// and level-curve stages work on it.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_bof {
namespace internal {

class Mesh_topology
{
public:
  static constexpr int no_face = -1;

  // The adjacency of `mesh` (edges sorted by their vertex pair, 1-rings in edge order).
  explicit Mesh_topology(const Mesh_arrays& mesh);

  struct Edge
  {
    std::array<int, 2> v;     // v[0] < v[1]
    std::array<int, 2> faces; // faces[1] == no_face on the boundary
  };

  std::size_t number_of_vertices() const { return m_n; }
  const std::vector<Edge>& edges() const { return m_edges; }
  // m_face_edges[f][k]: the edge from corner k to corner k+1 of face f.
  const std::array<int, 3>& face_edges(std::size_t f) const { return m_face_edges[f]; }
  bool is_boundary_edge(int e) const { return m_edges[static_cast<std::size_t>(e)].faces[1] == no_face; }

  // Neighbours of vertex v.
  std::pair<const int*, const int*> ring(std::size_t v) const
  {
    return {m_ring.data() + m_ring_start[v], m_ring.data() + m_ring_start[v + 1]};
  }

  // Vertices within `rings` edges of `source` (including it), by breadth-first search.
  // `mark` must be a vector of size n filled with 0; it is reset before returning.
  void ring_neighbourhood(std::size_t source, int rings, std::vector<int>& out, std::vector<char>& mark) const;

  std::size_t number_of_non_manifold_edges() const { return m_non_manifold_edges; }

private:
  std::size_t m_n;
  std::vector<Edge> m_edges;
  std::vector<std::array<int, 3>> m_face_edges;
  std::vector<int> m_ring_start, m_ring;
  std::size_t m_non_manifold_edges = 0;
};

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/internal/mesh_topology_impl.h>
#endif

#endif // CGAL_BOF_INTERNAL_MESH_TOPOLOGY_H
