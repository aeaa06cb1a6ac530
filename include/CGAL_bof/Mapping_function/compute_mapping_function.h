// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_MAPPING_FUNCTION_COMPUTE_MAPPING_FUNCTION_H
#define CGAL_BOF_MAPPING_FUNCTION_COMPUTE_MAPPING_FUNCTION_H

/// \file compute_mapping_function.h
/// Stage 3 of the pipeline: the scalar function whose level sets are the closed curves.
///
/// `F(v) = min_i d(v, V_i)` over the feature points V_i, with d a `SpectralDistance` (the
/// commute-time distance by default, seed eq. 2). The source point is `s = argmax_v F(v)` (the
/// vertex farthest from every extremity: the "centre" of the shape), and the function written
/// to the property map is `F(v) / F(s)`, in [0, 1], 0 at the feature points and 1 at the source.
///
/// Reading of the paper: eq. 3 writes `max`, but its prose ("the distance to the nearest feature
/// point"), the source ("the farthest point of all feature points") and §7 ("another source point
/// in the centre of the object") are consistent only with `min` (algorithms.md §1.3 of the project
/// notes). `Mapping_aggregation::MAXIMUM` reproduces the literal eq. 3 (then `s` is an
/// extremity and F/F(s) ranges over [min F/F(s), 1]).
///
/// Meshes with boundary (partial models, the seed paper's §7): a boundary loop of at least
/// `boundary_extremity_min_edges` edges (default 6) is where a part of the surface was cut off, so
/// it is an extremity of what remains — with the minimum aggregation its vertices join the feature
/// points in the minimum (F = 0 along the cut). The level sets near a cut are then closed loops
/// parallel to it, as they are near any extremity, instead of arcs that reach the boundary and
/// are dropped, and the source point stays away from the cut. Shorter loops (a missing triangle
/// or two, as in scanned or simplified meshes) are holes, not cuts, and are ignored. Closed meshes
/// are unaffected. When every vertex lies on such a loop (a strip that is all boundary) there is
/// nothing left to measure from the cuts, and the boundaries are ignored: the level sets are then
/// arcs that reach the boundary, dropped and counted in `Level_curve_statistics`.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/parameters.h>
#include <CGAL_bof/Spectral/Laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/spectral_distances.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <set>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofMappingFunction
/// How the distances to the feature points are combined (see the file documentation).
enum class Mapping_aggregation
{
  MINIMUM, ///< distance to the nearest feature point (default)
  MAXIMUM  ///< distance to the farthest feature point (the literal eq. 3)
};

namespace internal {

// The part of `Closest_feature_point_mapping::compute()` that does not depend on the distance:
// the minimum (`minimum`) or maximum over the feature rows of the distances in the embedding `e`
// of the `n` vertex rows, divided by its largest value; returns the row of that value (the source).
CGAL_BOF_INLINE std::size_t aggregate_feature_distances(const Spectral_embedding& e, Eigen::Index n,
                                                        const std::vector<std::size_t>& features, bool minimum,
                                                        Eigen::VectorXd& values);

} // namespace internal

/// \ingroup PkgCGAL_bofMappingFunction
/// `F(v) = min_i d(v, V_i)` (or max), normalised by its value at the source (see the file
/// documentation), for a model `SpectralDistance_` of `SpectralDistance`.
///
/// \cgalModels `MappingFunction`
template <class SpectralDistance_ = Commute_time_distance>
class Closest_feature_point_mapping
{
public:
  /// The spectral distance.
  typedef SpectralDistance_ Spectral_distance;

  /// The mapping with distance `d` and aggregation `a`.
  explicit Closest_feature_point_mapping(const Spectral_distance& d = Spectral_distance(),
                                         Mapping_aggregation a = Mapping_aggregation::MINIMUM)
    : m_distance(d), m_aggregation(a)
  {}

  /// Computes the normalised function on the vertex rows of `basis` from the feature rows; returns
  /// the source row. \throws Invalid_input when the function is constant (fewer than two distinct
  /// feature points, or a degenerate basis).
  std::size_t compute(const Laplace_beltrami_eigenbasis& basis, const std::vector<std::size_t>& features,
                      Eigen::VectorXd& values) const
  {
    const Eigen::Index n = static_cast<Eigen::Index>(basis.number_of_vertices());
    if(features.empty()) throw Invalid_input("mesh", "the mapping function needs at least one feature point");
    internal::debug_check_finite(basis.eigenvalues(), "mapping function", "an eigenvalue of the eigenbasis", "mesh");
    internal::debug_check_finite(basis.eigenvectors(), "mapping function", "an eigenvector entry of the eigenbasis", "mesh");
    const Spectral_embedding e(basis, m_distance);
    return internal::aggregate_feature_distances(e, n, features, m_aggregation == Mapping_aggregation::MINIMUM, values);
  }

  /// Writes `F(v)/F(s)` for every vertex of `tm` to `value_map` and returns the source vertex.
  /// `features` is a range of vertex descriptors; `np` gives the `vertex_index_map` used for
  /// `basis`.
  template <class TriangleMesh, class VertexRange, class VertexValueMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor
  operator()(const TriangleMesh& tm, const Laplace_beltrami_eigenbasis& basis, const VertexRange& features,
             VertexValueMap value_map, const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    std::vector<std::size_t> rows;
    for(auto v : features) rows.push_back(static_cast<std::size_t>(get(vim, v)));
    const std::size_t min_edges =
        choose_parameter(get_parameter(np, internal_np::boundary_extremity_min_edges), std::size_t(6));
    if(m_aggregation == Mapping_aggregation::MINIMUM && min_edges > 0)
      append_cut_boundary_rows(tm, vim, min_edges, rows);
    Eigen::VectorXd values;
    const std::size_t s = compute(basis, rows, values);
    typename boost::graph_traits<TriangleMesh>::vertex_descriptor source_vertex = *vertices(tm).begin();
    for(auto v : vertices(tm))
    {
      const std::size_t r = static_cast<std::size_t>(get(vim, v));
      put(value_map, v, values[static_cast<Eigen::Index>(r)]);
      if(r == s) source_vertex = v;
    }
    return source_vertex;
  }

private:
  // Appends the rows of the vertices of every boundary loop of at least `min_edges` edges, unless
  // these loops hold every vertex of the mesh.
  template <class TriangleMesh, class VertexIndexMap>
  static void append_cut_boundary_rows(const TriangleMesh& tm, const VertexIndexMap& vim, std::size_t min_edges,
                                       std::vector<std::size_t>& rows)
  {
    typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
    std::set<halfedge_descriptor> visited;
    std::vector<std::size_t> loop, cut;
    for(halfedge_descriptor h : halfedges(tm))
    {
      if(!CGAL::is_border(h, tm) || visited.count(h)) continue;
      loop.clear();
      halfedge_descriptor g = h;
      do
      {
        visited.insert(g);
        loop.push_back(static_cast<std::size_t>(get(vim, target(g, tm))));
        g = next(g, tm);
      } while(g != h && loop.size() <= num_halfedges(tm));
      if(loop.size() >= min_edges) cut.insert(cut.end(), loop.begin(), loop.end());
    }
    if(std::set<std::size_t>(cut.begin(), cut.end()).size() < static_cast<std::size_t>(num_vertices(tm)))
      rows.insert(rows.end(), cut.begin(), cut.end());
  }

  Spectral_distance m_distance;
  Mapping_aggregation m_aggregation;
};

/// \ingroup PkgCGAL_bofMappingFunction
/// Computes the mapping function of `tm` (see the file documentation), writes it to
/// `value_map` and returns the source vertex.
///
/// \param tm the mesh (not modified)
/// \param basis the eigenbasis of `tm`, computed with the same vertex index map
/// \param features a range of vertex descriptors (the feature points)
/// \param value_map a `WritablePropertyMap` from vertices to `double`
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `spectral_distance` | the distance to the feature points | a model of `SpectralDistance` | `Commute_time_distance()` |
/// | `mapping_aggregation` | min (nearest feature point) or max (literal eq. 3) | `Mapping_aggregation` | `MINIMUM` |
/// | `boundary_extremity_min_edges` | a boundary loop of at least this many edges is a cut, hence an extremity (minimum aggregation only; 0: boundaries ignored) | `std::size_t` | `6` |
/// | `vertex_index_map` | row of each vertex | a model of `ReadablePropertyMap` | `CGAL::get_initialized_vertex_index_map(tm, np)` |
template <class TriangleMesh, class VertexRange, class VertexValueMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
compute_mapping_function(const TriangleMesh& tm, const Laplace_beltrami_eigenbasis& basis, const VertexRange& features,
                         VertexValueMap value_map, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto distance = choose_parameter(get_parameter(np, internal_np::spectral_distance), Commute_time_distance());
  const Mapping_aggregation aggregation =
      choose_parameter(get_parameter(np, internal_np::mapping_aggregation), Mapping_aggregation::MINIMUM);
  typedef typename std::decay<decltype(distance)>::type Distance;
  return Closest_feature_point_mapping<Distance>(distance, aggregation)(tm, basis, features, value_map, np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Mapping_function/internal/compute_mapping_function_impl.h>
#endif

#endif // CGAL_BOF_MAPPING_FUNCTION_COMPUTE_MAPPING_FUNCTION_H
