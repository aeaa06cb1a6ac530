// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_FEATURE_POINTS_DETECT_FEATURE_POINTS_H
#define CGAL_BOF_FEATURE_POINTS_DETECT_FEATURE_POINTS_H

/// \file detect_feature_points.h
/// Stage 2 of the pipeline: feature points (extremities) of a mesh from the diffusion distance.
///
/// The seed paper (§3): "In a large time t, global properties are detected and the farthest two
/// feature points are computed. In a small time t, from the farthest two points, we compute the
/// local minimum diffusion distance (vertex with all its level-one neighbours that have a higher
/// value) to detect the other feature points." The default model, `Diffusion_extremity_detector`,
/// reads it as follows (algorithms.md §1.2 of the project notes):
/// 1. the farthest pair (v1, v2) under the diffusion distance d_{t_L} at the large time
///    `t_L = 4 ln 10 / λ_2` (double sweep in the diffusion embedding, until stable);
/// 2. f_j = d_{t_S}(·, v_j) at the small time `t_S = 4 ln 10 / λ_15` for j = 1, 2;
/// 3. E_j = the strict 1-ring local extrema of f_j (ties broken by vertex row); the rule is a
///    parameter: `DIFFUSION_DISTANCE_MAXIMUM` (default: the extremities are the vertices farthest
///    from v_j locally — the local minima of a *distance* from v_j are only v_j itself, so the
///    paper's "minimum" is read as a slip), `DIFFUSION_DISTANCE_MINIMUM` (the literal wording),
///    `HEAT_KERNEL_MINIMUM` (local minima of the heat K(t_S, v_j, ·) received from v_j, the other
///    reading under which "minimum" is meaningful);
/// 4. the feature points are v1, v2 and the points of E_1 that have a point of E_2 within
///    `intersection_radius` rings (extrema seen from both sources; the Tierny–Vandeborre–Daoudi
///    construction), then merged: a candidate is dropped when an accepted point lies within
///    `merge_radius` rings (candidates taken by decreasing f_1 + f_2). At least two points
///    (v1 ≠ v2) are always returned.
/// Times are in units of area (unit-area eigenbasis); the defaults are scale free. With a
/// truncated basis the small time must stay above `4 ln 10 / λ_k` (the heat kernel truncation
/// limit): `t_S` is clamped to it.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/mesh_topology.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/internal/mesh_arrays.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofFeaturePoints
/// Which 1-ring extrema of the small-time function are extremities (see the file documentation).
enum class Extremum_rule
{
  DIFFUSION_DISTANCE_MAXIMUM, ///< local maxima of d_{t_S}(·, v_j) (default)
  DIFFUSION_DISTANCE_MINIMUM, ///< local minima of d_{t_S}(·, v_j) (the paper's literal wording)
  HEAT_KERNEL_MINIMUM         ///< local minima of K(t_S, v_j, ·)
};

/// \ingroup PkgCGAL_bofFeaturePoints
/// The default feature-point detector (see the file documentation).
///
/// \cgalModels `FeatureDetector`
class Diffusion_extremity_detector
{
public:
  /// Builds the detector from named parameters:
  /// | name | description | type | default |
  /// |---|---|---|---|
  /// | `large_diffusion_time` | t_L; a value ≤ 0 means `4 ln 10 / λ_2` | `double` | `0` (spectrum default) |
  /// | `small_diffusion_time` | t_S; a value ≤ 0 means `4 ln 10 / λ_15` (λ_k if k < 15) | `double` | `0` (spectrum default) |
  /// | `extremum_rule` | which local extrema | `Extremum_rule` | `DIFFUSION_DISTANCE_MAXIMUM` |
  /// | `intersection_radius` | rings within which an extremum must be seen from both sources | `int` | `2` |
  /// | `merge_radius` | rings within which two feature points are merged | `int` | `2` |
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Diffusion_extremity_detector(const NamedParameters& np = CGAL::parameters::default_values())
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    m_t_large = choose_parameter(get_parameter(np, internal_np::large_diffusion_time), 0.0);
    m_t_small = choose_parameter(get_parameter(np, internal_np::small_diffusion_time), 0.0);
    m_rule = choose_parameter(get_parameter(np, internal_np::extremum_rule), Extremum_rule::DIFFUSION_DISTANCE_MAXIMUM);
    m_intersection_radius = choose_parameter(get_parameter(np, internal_np::intersection_radius), 2);
    m_merge_radius = choose_parameter(get_parameter(np, internal_np::merge_radius), 2);
  }

  /// The large time used for `basis`.
  double large_time(const Laplace_beltrami_eigenbasis& basis) const;
  /// The small time used for `basis` (clamped to the truncation limit `4 ln 10 / λ_k`).
  double small_time(const Laplace_beltrami_eigenbasis& basis) const;

  /// Detects the feature points on the mesh given by its index topology; returns vertex rows,
  /// v1 and v2 first.
  std::vector<std::size_t> detect(const internal::Mesh_topology& topology, const Laplace_beltrami_eigenbasis& basis) const;

  /// Writes the feature points of `tm` (vertex descriptors, v1 and v2 first) to `out`. `np`
  /// gives `vertex_point_map` / `vertex_index_map` (the index map must be the one the basis was
  /// computed with).
  template <class TriangleMesh, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
  OutputIterator operator()(const TriangleMesh& tm, const Laplace_beltrami_eigenbasis& basis, OutputIterator out,
                            const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    const internal::Mesh_arrays arrays = internal::make_mesh_arrays(tm, np);
    const internal::Mesh_topology topology(arrays);
    const std::vector<std::size_t> rows = detect(topology, basis);
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> by_row(arrays.number_of_vertices());
    for(auto v : vertices(tm)) by_row[static_cast<std::size_t>(get(vim, v))] = v;
    for(std::size_t r : rows) *out++ = by_row[r];
    return out;
  }

private:
  double m_t_large = 0, m_t_small = 0;
  Extremum_rule m_rule = Extremum_rule::DIFFUSION_DISTANCE_MAXIMUM;
  int m_intersection_radius = 2, m_merge_radius = 2;
};

/// \ingroup PkgCGAL_bofFeaturePoints
/// Detects the feature points of `tm` from its eigenbasis and writes them (vertex descriptors)
/// to `out`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param tm the mesh (not modified)
/// \param basis the eigenbasis of `tm`, computed with the same vertex index map
/// \param out an output iterator receiving the feature points (`vertex_descriptor`), v1 and v2 first
/// \param np optional named parameters: those of `Diffusion_extremity_detector`, plus
/// | name | description | type | default |
/// |---|---|---|---|
/// | `feature_detector` | the detector | a model of `FeatureDetector` | `Diffusion_extremity_detector(np)` |
/// | `vertex_point_map` | the point of each vertex | a model of `ReadablePropertyMap` | `get_const_property_map(CGAL::vertex_point, tm)` |
/// | `vertex_index_map` | row of each vertex | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(tm, np)` |
template <class TriangleMesh, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator detect_feature_points(const TriangleMesh& tm, const Laplace_beltrami_eigenbasis& basis, OutputIterator out,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto detector = choose_parameter(get_parameter(np, internal_np::feature_detector), Diffusion_extremity_detector(np));
  return detector(tm, basis, out, np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Feature_points/internal/detect_feature_points_impl.h>
#endif

#endif // CGAL_BOF_FEATURE_POINTS_DETECT_FEATURE_POINTS_H
