// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_LEVEL_CURVES_MARCHING_TRIANGLES_EXTRACTOR_H
#define CGAL_BOF_LEVEL_CURVES_MARCHING_TRIANGLES_EXTRACTOR_H

/// \file Marching_triangles_extractor.h
/// The default model of `CurveExtractor`: closed level curves of a piecewise-linear vertex
/// function, by marching triangles, without modifying the mesh.
///
/// Rules (stated here because the elastic distance and the tests depend on them):
/// - **Symbolic perturbation.** A vertex is *above* the level c iff `f(v) > c`; a vertex with
///   `f(v) == c` counts as *below*. A face with mixed labels has exactly two crossing edges; the
///   crossing point on the edge from the below vertex a to the above vertex b is
///   `x_a + (c − f_a)/(f_b − f_a) (x_b − x_a)`. A vertex exactly at c yields the same point on
///   several consecutive edges; such coincident consecutive points are merged, so a curve never
///   holds a duplicated point, and none is missing.
/// - **Chaining.** In each crossing face the segment goes from the crossing of the edge where the
///   face boundary (in the face's own counter-clockwise order) passes from above to below, to the
///   crossing of the edge where it passes from below to above; the next face is the other face of
///   that second edge. One curve per connected loop.
/// - **Orientation.** Consequently, with consistently oriented faces, the side where f is higher
///   is on the **left** of the curve when looking along the face normals (from outside for an
///   outward-oriented closed mesh). All curves of all meshes follow this rule, which matters
///   because the elastic distance is invariant to orientation-preserving reparametrisations only.
/// - **Dropped loops.** A chain that reaches a boundary edge is open and dropped (partial meshes);
///   a loop with fewer than `minimum_loop_size` points (default 8) or shorter than
///   `minimum_loop_length · √area` (default 1e-3) is dropped. Both are counted in the
///   statistics. A face whose three vertices are exactly at c is below: no segment.
/// - **Output.** Each loop is resampled to `number_of_samples_per_curve` points (default 100)
///   uniformly in arc length (periodic linear interpolation, starting at the first crossing
///   point), centred (mean of the samples at the origin) and scaled to unit length
///   (`Closed_curve_3`); its original length, centroid and number of crossing points are kept, and
///   optionally the surface location of every sample.

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/mesh_topology.h>
#include <CGAL_bof/internal/resample_closed_polygon.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofLevelCurves
/// What an extraction produced and dropped.
struct Level_curve_statistics
{
  /// Levels requested.
  std::size_t levels = 0;
  /// Closed loops kept (= curves written).
  std::size_t curves = 0;
  /// Chains dropped because they reach the boundary of the mesh.
  std::size_t open_loops_dropped = 0;
  /// Loops dropped because they are too small.
  std::size_t tiny_loops_dropped = 0;
  /// Levels without any kept curve.
  std::size_t empty_levels = 0;
  /// Number of kept curves per level (index 0 = level 1).
  std::vector<std::size_t> curves_per_level;
};

/// \ingroup PkgCGAL_bofLevelCurves
/// Non-mutating marching-triangles extraction of closed level curves (see the file documentation).
///
/// \cgalModels `CurveExtractor`
class Marching_triangles_extractor
{
public:
  /// Builds the extractor from named parameters:
  /// | name | description | type | default |
  /// |---|---|---|---|
  /// | `number_of_samples_per_curve` | samples T of each output curve | `std::size_t` | `100` |
  /// | `minimum_loop_size` | loops with fewer crossing points are dropped | `std::size_t` | `8` |
  /// | `minimum_loop_length` | loops shorter than this times √area are dropped | `double` | `1e-3` |
  /// | `keep_surface_locations` | store the surface location of every sample | `bool` | `false` |
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Marching_triangles_extractor(const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    m_samples = choose_parameter(get_parameter(np, internal_np::number_of_samples_per_curve), std::size_t(100));
    m_min_size = choose_parameter(get_parameter(np, internal_np::minimum_loop_size), std::size_t(8));
    m_min_length = choose_parameter(get_parameter(np, internal_np::minimum_loop_length), 1e-3);
    m_locations = choose_parameter(get_parameter(np, internal_np::keep_surface_locations), false);
    if(m_samples < 4) throw Invalid_input("parameters", "number_of_samples_per_curve must be at least 4");
  }

  /// Number of samples per output curve.
  std::size_t number_of_samples() const { return m_samples; }

  /// Index-based extraction: `values` has one entry per vertex row of `mesh`; level ℓ (1-based)
  /// is `isovalues[ℓ-1]`. Writes `Closed_curve_3` objects to `out`, level by level.
  template <class OutputIterator>
  OutputIterator extract(const internal::Mesh_arrays& mesh, const internal::Mesh_topology& topology,
                         const Eigen::VectorXd& values, const std::vector<double>& isovalues, OutputIterator out,
                         Level_curve_statistics* statistics = nullptr) const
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
        *out++ = std::move(curve);
        ++st.curves;
        ++st.curves_per_level[level];
      }
    }
    for(std::size_t c : st.curves_per_level)
      if(c == 0) ++st.empty_levels;
    return out;
  }

  /// Generic extraction: the closed curves of `tm` at the levels `isovalues` of the function
  /// `value_map` (a `ReadablePropertyMap` from vertices to a number type), written to `out` as
  /// `Closed_curve_3`. Locations refer to the rows of the vertex index map of `np`.
  template <class TriangleMesh, class VertexValueMap, class ValueRange, class OutputIterator,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  OutputIterator operator()(const TriangleMesh& tm, VertexValueMap value_map, const ValueRange& isovalues,
                            OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const internal::Mesh_arrays arrays = internal::make_mesh_arrays(tm, np);
    const internal::Mesh_topology topology(arrays);
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    Eigen::VectorXd values(static_cast<Eigen::Index>(arrays.number_of_vertices()));
    for(auto v : vertices(tm)) values[static_cast<Eigen::Index>(get(vim, v))] = static_cast<double>(get(value_map, v));
    std::vector<double> levels(std::begin(isovalues), std::end(isovalues));
    Level_curve_statistics* st = choose_parameter(get_parameter(np, internal_np::curve_statistics),
                                                  static_cast<Level_curve_statistics*>(nullptr));
    return extract(arrays, topology, values, levels, out, st);
  }

private:
  static Eigen::Vector3d point(const internal::Mesh_arrays& mesh, int v)
  {
    const auto& p = mesh.points[static_cast<std::size_t>(v)];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  }

  static int other_face(const internal::Mesh_topology& topology, int edge, int face)
  {
    const auto& e = topology.edges()[static_cast<std::size_t>(edge)];
    return e.faces[0] == face ? e.faces[1] : e.faces[0];
  }

  static Eigen::Vector3d polyline_centroid(const Eigen::Matrix<double, 3, Eigen::Dynamic>& P)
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

  // Barycentric location in `tri` of (1-s) * A + s * B, A and B given as (v0, v1, weight of v1)
  // on two edges of the triangle.
  static Surface_location location_in_face(const std::array<int, 3>& tri, const std::array<double, 3>& A,
                                           const std::array<double, 3>& B, double s)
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

  std::size_t m_samples = 100, m_min_size = 8;
  double m_min_length = 1e-3;
  bool m_locations = false;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_LEVEL_CURVES_MARCHING_TRIANGLES_EXTRACTOR_H
