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

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/mesh_topology.h>
#include <CGAL_bof/internal/resample_closed_polygon.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <utility>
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

namespace internal {

// Where the non-template part of `Marching_triangles_extractor::extract()` writes the curves.
class Closed_curve_sink
{
public:
  virtual ~Closed_curve_sink() = default;
  virtual void put(Closed_curve_3&& curve) = 0;
};

// Writes the curves to an output iterator (held by reference: it is advanced in place).
template <class OutputIterator>
class Output_iterator_curve_sink final : public Closed_curve_sink
{
public:
  explicit Output_iterator_curve_sink(OutputIterator& out) : m_out(out) {}
  void put(Closed_curve_3&& curve) override { *m_out++ = std::move(curve); }

private:
  OutputIterator& m_out;
};

} // namespace internal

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
    internal::Output_iterator_curve_sink<OutputIterator> sink(out);
    extract_curves(mesh, topology, values, isovalues, sink, statistics);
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
  // The extraction of `extract()`, writing each curve to `sink` as soon as it is complete.
  void extract_curves(const internal::Mesh_arrays& mesh, const internal::Mesh_topology& topology,
                      const Eigen::VectorXd& values, const std::vector<double>& isovalues,
                      internal::Closed_curve_sink& sink, Level_curve_statistics* statistics) const;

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

  static Eigen::Vector3d polyline_centroid(const Eigen::Matrix<double, 3, Eigen::Dynamic>& P);

  // Barycentric location in `tri` of (1-s) * A + s * B, A and B given as (v0, v1, weight of v1)
  // on two edges of the triangle.
  static Surface_location location_in_face(const std::array<int, 3>& tri, const std::array<double, 3>& A,
                                           const std::array<double, 3>& B, double s);

  std::size_t m_samples = 100, m_min_size = 8;
  double m_min_length = 1e-3;
  bool m_locations = false;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Level_curves/internal/Marching_triangles_extractor_impl.h>
#endif

#endif // CGAL_BOF_LEVEL_CURVES_MARCHING_TRIANGLES_EXTRACTOR_H
