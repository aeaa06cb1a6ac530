// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_LEVEL_CURVES_INTERNAL_MARCHING_TRIANGLES_EXTRACTOR_IMPL_H
#define CGAL_BOF_LEVEL_CURVES_INTERNAL_MARCHING_TRIANGLES_EXTRACTOR_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Level_curves/Marching_triangles_extractor.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Level_curves/Marching_triangles_extractor.h>

#include <Eigen/Geometry> // cross()

#include <cmath>

namespace CGAL_bof {

CGAL_BOF_INLINE void Marching_triangles_extractor::extract_curves(const internal::Mesh_arrays& mesh,
                                                                  const internal::Mesh_topology& topology,
                                                                  const Eigen::VectorXd& values,
                                                                  const std::vector<double>& isovalues,
                                                                  internal::Closed_curve_sink& sink,
                                                                  Level_curve_statistics* statistics) const
{
  Level_curve_statistics local;
  Level_curve_statistics& st = statistics ? *statistics : local;
  st = Level_curve_statistics();
  st.levels = isovalues.size();
  st.curves_per_level.assign(isovalues.size(), 0);
  const std::size_t n = mesh.number_of_vertices();
  if(static_cast<std::size_t>(values.size()) != n)
    throw Invalid_input("mesh", "the function has " + std::to_string(values.size()) + " values for " +
                                    std::to_string(n) + " vertices");
  if(!values.allFinite()) throw Invalid_input("mesh", "the function has non-finite values");
  const std::size_t nf = mesh.triangles.size();
  double area = 0, sum_len = 0;
  for(const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d a = point(mesh, t[0]), b = point(mesh, t[1]), c = point(mesh, t[2]);
    area += 0.5 * (b - a).cross(c - a).norm();
    sum_len += (b - a).norm();
  }
  // Finite coordinates whose area overflows would make every loop "tiny" (min_length = inf):
  // an error, not an empty result. With a finite area, no curve length can overflow.
  internal::check_finite(area, "level curves", "the area of the mesh (coordinates too large)", "mesh");
  const double min_length = m_min_length * std::sqrt(area);
  const double merge_tol = 1e-14 * (nf > 0 ? sum_len / double(nf) : 1.0);

  std::vector<char> above(n);
  std::vector<int> out_edge(nf, -1), in_edge(nf, -1);
  std::vector<char> visited(nf, 0);
  std::vector<int> crossing_faces;
  std::vector<int> chain;
  for(std::size_t level = 0; level < isovalues.size(); ++level)
  {
    const double c = isovalues[level];
    for(std::size_t v = 0; v < n; ++v) above[v] = values[static_cast<Eigen::Index>(v)] > c;
    crossing_faces.clear();
    for(std::size_t f = 0; f < nf; ++f)
    {
      const auto& t = mesh.triangles[f];
      const int na = above[static_cast<std::size_t>(t[0])] + above[static_cast<std::size_t>(t[1])] + above[static_cast<std::size_t>(t[2])];
      if(na == 0 || na == 3) continue;
      for(int k = 0; k < 3; ++k)
      {
        const bool a0 = above[static_cast<std::size_t>(t[k])], a1 = above[static_cast<std::size_t>(t[(k + 1) % 3])];
        if(a0 && !a1) in_edge[f] = topology.face_edges(f)[k];
        if(!a0 && a1) out_edge[f] = topology.face_edges(f)[k];
      }
      visited[f] = 0;
      crossing_faces.push_back(static_cast<int>(f));
    }
    int loop_index = 0;
    for(int f0 : crossing_faces)
    {
      if(visited[static_cast<std::size_t>(f0)]) continue;
      chain.clear();
      bool open = false;
      int f = f0;
      while(true)
      {
        visited[static_cast<std::size_t>(f)] = 1;
        chain.push_back(f);
        const int g = other_face(topology, out_edge[static_cast<std::size_t>(f)], f);
        if(g == internal::Mesh_topology::no_face) { open = true; break; }
        if(g == f0) break;
        if(visited[static_cast<std::size_t>(g)]) { open = true; break; } // inconsistent orientation
        f = g;
      }
      if(open)
      {
        // mark the rest of the open chain, backwards from f0
        int b = f0;
        while(true)
        {
          const int g = other_face(topology, in_edge[static_cast<std::size_t>(b)], b);
          if(g == internal::Mesh_topology::no_face || visited[static_cast<std::size_t>(g)]) break;
          visited[static_cast<std::size_t>(g)] = 1;
          b = g;
        }
        ++st.open_loops_dropped;
        continue;
      }
      // Crossing points q_i on out_edge(f_i); segment (q_{i-1}, q_i) lies in face f_i.
      std::vector<Eigen::Vector3d> q;
      std::vector<int> seg_face;            // face of the segment ending at q_i
      std::vector<std::array<double, 3>> edge_loc; // (v0, v1, weight of v1) of q_i
      q.reserve(chain.size());
      for(int fc : chain)
      {
        const int e = out_edge[static_cast<std::size_t>(fc)];
        const auto& ed = topology.edges()[static_cast<std::size_t>(e)];
        const int a = ed.v[0], b = ed.v[1];
        const double fa = values[a], fb = values[b];
        // interpolate from the below vertex lo to the above vertex hi
        const bool a_above = above[static_cast<std::size_t>(a)];
        const int lo = a_above ? b : a, hi = a_above ? a : b;
        const double flo = a_above ? fb : fa, fhi = a_above ? fa : fb;
        const double s = (c - flo) / (fhi - flo);
        const Eigen::Vector3d p = point(mesh, lo) + s * (point(mesh, hi) - point(mesh, lo));
        if(!q.empty() && (p - q.back()).norm() <= merge_tol) continue; // a vertex exactly at c
        q.push_back(p);
        seg_face.push_back(fc);
        const double w1 = (hi == b) ? s : 1.0 - s;
        edge_loc.push_back({double(a), double(b), w1});
      }
      if(q.size() > 1 && (q.front() - q.back()).norm() <= merge_tol)
      {
        seg_face.front() = seg_face.back();
        q.pop_back();
        seg_face.pop_back();
        edge_loc.pop_back();
      }
      Eigen::Matrix<double, 3, Eigen::Dynamic> P(3, static_cast<Eigen::Index>(q.size()));
      for(std::size_t i = 0; i < q.size(); ++i) P.col(static_cast<Eigen::Index>(i)) = q[i];
      const double length = q.size() >= 2 ? internal::closed_polyline_length(P) : 0.0;
      if(q.size() < m_min_size || !(length >= min_length) || q.size() < 3)
      {
        ++st.tiny_loops_dropped;
        continue;
      }
      std::vector<std::size_t> segment;
      std::vector<double> fraction;
      Closed_curve_3::Samples S = internal::resample_closed_polyline(P, m_samples, &segment, &fraction);
      Closed_curve_3 curve;
      curve.level = static_cast<int>(level) + 1;
      curve.loop = loop_index++;
      curve.level_value = c;
      curve.length = length;
      curve.relative_length = length / std::sqrt(area);
      const Eigen::Vector3d centroid = polyline_centroid(P);
      curve.centroid = {centroid[0], centroid[1], centroid[2]};
      curve.original_size = q.size();
      if(m_locations)
      {
        curve.locations.resize(m_samples);
        for(std::size_t k = 0; k < m_samples; ++k)
        {
          const std::size_t i = segment[k], j = (i + 1) % q.size();
          const int face = seg_face[j];
          curve.locations[k] = location_in_face(mesh.triangles[static_cast<std::size_t>(face)], edge_loc[i], edge_loc[j], fraction[k]);
        }
      }
      const Eigen::Vector3d mean = S.rowwise().mean();
      S.colwise() -= mean;
      const double resampled_length = internal::closed_polyline_length(S);
      internal::check_finite(resampled_length, "level curves", "the length of a resampled curve", "mesh");
      if(!(resampled_length > 0)) { ++st.tiny_loops_dropped; continue; }
      S /= resampled_length;
      curve.normalization_scale = resampled_length;
      curve.normalization_offset = {mean[0], mean[1], mean[2]};
      curve.samples() = std::move(S);
      internal::check_finite(curve.samples(), "level curves", "a sample of a curve (coordinate, sample)", "mesh");
      internal::check_finite(curve.relative_length, "level curves", "the relative length of a curve", "mesh");
      internal::check_finite(centroid, "level curves", "the centroid of a curve", "mesh");
      sink.put(std::move(curve));
      ++st.curves;
      ++st.curves_per_level[level];
    }
  }
  for(std::size_t c : st.curves_per_level)
    if(c == 0) ++st.empty_levels;
}

CGAL_BOF_INLINE Eigen::Vector3d Marching_triangles_extractor::polyline_centroid(
    const Eigen::Matrix<double, 3, Eigen::Dynamic>& P)
{
  // centroid of the polygon as a curve (length-weighted segment midpoints)
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double l = 0;
  for(Eigen::Index i = 0; i < P.cols(); ++i)
  {
    const Eigen::Vector3d a = P.col(i), b = P.col((i + 1) % P.cols());
    const double s = (b - a).norm();
    c += s * 0.5 * (a + b);
    l += s;
  }
  return l > 0 ? Eigen::Vector3d(c / l) : Eigen::Vector3d(P.rowwise().mean());
}

CGAL_BOF_INLINE Surface_location Marching_triangles_extractor::location_in_face(
    const std::array<int, 3>& tri, const std::array<double, 3>& A, const std::array<double, 3>& B, double s)
{
  Surface_location loc;
  for(int k = 0; k < 3; ++k)
  {
    loc.vertices[static_cast<std::size_t>(k)] = static_cast<std::size_t>(tri[static_cast<std::size_t>(k)]);
    loc.weights[static_cast<std::size_t>(k)] = 0;
  }
  auto add = [&](int v, double w) {
    for(int k = 0; k < 3; ++k)
      if(tri[static_cast<std::size_t>(k)] == v) { loc.weights[static_cast<std::size_t>(k)] += w; return; }
  };
  add(static_cast<int>(A[0]), (1 - s) * (1 - A[2]));
  add(static_cast<int>(A[1]), (1 - s) * A[2]);
  add(static_cast<int>(B[0]), s * (1 - B[2]));
  add(static_cast<int>(B[1]), s * B[2]);
  return loc;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_LEVEL_CURVES_INTERNAL_MARCHING_TRIANGLES_EXTRACTOR_IMPL_H
