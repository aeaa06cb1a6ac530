// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_MESH_TOPOLOGY_IMPL_H
#define CGAL_BOF_INTERNAL_MESH_TOPOLOGY_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/internal/mesh_topology.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/internal/mesh_topology.h>

#include <algorithm>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE Mesh_topology::Mesh_topology(const Mesh_arrays& mesh) : m_n(mesh.number_of_vertices())
{
  const std::size_t nf = mesh.triangles.size();
  // Edges: sort (min, max, face, corner) records.
  struct Record
  {
    int a, b, face, side;
  };
  std::vector<Record> rec;
  rec.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k)
    {
      const int u = mesh.triangles[f][k], v = mesh.triangles[f][(k + 1) % 3];
      rec.push_back({std::min(u, v), std::max(u, v), static_cast<int>(f), k});
    }
  std::sort(rec.begin(), rec.end(), [](const Record& x, const Record& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
  });
  m_face_edges.assign(nf, {-1, -1, -1});
  for(std::size_t i = 0; i < rec.size();)
  {
    std::size_t j = i;
    while(j < rec.size() && rec[j].a == rec[i].a && rec[j].b == rec[i].b) ++j;
    const int e = static_cast<int>(m_edges.size());
    Edge edge;
    edge.v = {rec[i].a, rec[i].b};
    edge.faces = {rec[i].face, j - i > 1 ? rec[i + 1].face : no_face};
    if(j - i > 2) m_non_manifold_edges += 1; // cannot happen for a FaceGraph; counted for safety
    m_edges.push_back(edge);
    for(std::size_t r = i; r < j; ++r) m_face_edges[static_cast<std::size_t>(rec[r].face)][rec[r].side] = e;
    i = j;
  }
  // 1-rings (CSR) from the edges.
  std::vector<int> degree(m_n, 0);
  for(const Edge& e : m_edges)
  {
    ++degree[static_cast<std::size_t>(e.v[0])];
    ++degree[static_cast<std::size_t>(e.v[1])];
  }
  m_ring_start.assign(m_n + 1, 0);
  for(std::size_t v = 0; v < m_n; ++v) m_ring_start[v + 1] = m_ring_start[v] + degree[v];
  m_ring.assign(static_cast<std::size_t>(m_ring_start[m_n]), 0);
  std::vector<int> fill(m_ring_start.begin(), m_ring_start.end() - 1);
  for(const Edge& e : m_edges)
  {
    m_ring[static_cast<std::size_t>(fill[static_cast<std::size_t>(e.v[0])]++)] = e.v[1];
    m_ring[static_cast<std::size_t>(fill[static_cast<std::size_t>(e.v[1])]++)] = e.v[0];
  }
}

CGAL_BOF_INLINE void Mesh_topology::ring_neighbourhood(std::size_t source, int rings, std::vector<int>& out,
                                                       std::vector<char>& mark) const
{
  out.clear();
  out.push_back(static_cast<int>(source));
  mark[source] = 1;
  std::size_t begin = 0;
  for(int r = 0; r < rings; ++r)
  {
    const std::size_t end = out.size();
    for(std::size_t i = begin; i < end; ++i)
    {
      auto rg = ring(static_cast<std::size_t>(out[i]));
      for(const int* p = rg.first; p != rg.second; ++p)
        if(!mark[static_cast<std::size_t>(*p)])
        {
          mark[static_cast<std::size_t>(*p)] = 1;
          out.push_back(*p);
        }
    }
    begin = end;
  }
  for(int v : out) mark[static_cast<std::size_t>(v)] = 0;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_MESH_TOPOLOGY_IMPL_H
