// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 3: the normalised scalar function whose level sets are the closed curves, and its source point.

\cgalConcept

The concept `MappingFunction` describes stage 3: the scalar function on the vertices whose level
sets are the closed curves, computed from the eigenbasis and the feature points, together with its
source point (the vertex where it is maximal).

Requirements on the output, on which stage 4 relies: the function written to `value_map` is
normalised so that its maximum, 1, is reached at the returned source vertex, and non-negative
(the default model gives 0 at the feature points with its default `MINIMUM` aggregation), because `CGAL_bof::extract_level_curves()` cuts it at the fixed iso-values
\f$c_\ell = 1 - \ell/(L+1)\f$, \f$\ell = 1..L\f$.

How to swap it: `CGAL_bof::compute_mapping_function()` always uses the default model, with the
spectral distance and the aggregation chosen by the named parameters `spectral_distance` and
`mapping_aggregation`; `CGAL_bof::extract_shape_curves()` calls that function. To use another
model, call stages 2–4 one by one: `CGAL_bof::detect_feature_points()`, the model, then
`CGAL_bof::extract_level_curves()` on the property map it wrote.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Closest_feature_point_mapping (default, with CGAL_bof::Commute_time_distance)}
\cgalHasModelsEnd

\sa \ref bof_mapping_function
*/
class MappingFunction
{
public:
  /// Writes the normalised function of every vertex of `tm` to `value_map` and returns the
  /// source vertex.
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  /// \tparam VertexRange a range of `boost::graph_traits<TriangleMesh>::vertex_descriptor`
  /// \tparam VertexValueMap a model of `WritablePropertyMap` from vertices to `double`
  /// \param tm the mesh
  /// \param basis the eigenbasis of `tm` (rows in the order of the `vertex_index_map` of `np`)
  /// \param features the feature points (stage 2)
  /// \param value_map receives the function, in \f$[0, 1]\f$
  /// \param np named parameters; `vertex_index_map` must be honoured
  template <class TriangleMesh, class VertexRange, class VertexValueMap, class NamedParameters>
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor
  operator()(const TriangleMesh& tm, const CGAL_bof::Laplace_beltrami_eigenbasis& basis,
             const VertexRange& features, VertexValueMap value_map, const NamedParameters& np) const;
};
