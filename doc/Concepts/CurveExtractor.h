// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 4: the closed level curves of a vertex function at given iso-values.

\cgalConcept

The concept `CurveExtractor` describes stage 4: it extracts the closed level curves of a vertex
function at given iso-values and writes them as `CGAL_bof::Closed_curve_3` objects.

A model is passed with the named parameter `curve_extractor` to `CGAL_bof::extract_level_curves()`
(and so to `CGAL_bof::extract_shape_curves()`), which calls it with the iso-values
`CGAL_bof::uniform_levels(number_of_levels)` and its whole named-parameter pack. It is copied; its
call operator is `const` and must not modify the mesh.

Requirements on every curve written (the later stages depend on them):
- it is a **closed** loop of the level set; loops that reach a boundary of the mesh are dropped;
- `level` is the 1-based index of its iso-value in `isovalues`, `loop` its index among the loops
  of that level, `level_value` the iso-value;
- the samples follow the conventions of `Closed_curve_3.h`: `T` distinct points uniformly spaced
  in arc length, centred, scaled to unit length, with `length`, `relative_length`, `centroid`,
  `normalization_scale` and `normalization_offset` filled;
- all curves of all meshes follow one **orientation rule** (the default model: the side where the
  function is higher is on the left when looking along the face normals), because the elastic
  distance is invariant to orientation-preserving reparametrisations only.

A model should also honour the named parameter `curve_statistics` (`CGAL_bof::Level_curve_statistics*`)
when it is given.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Marching_triangles_extractor (default)}
\cgalHasModelsEnd

\sa \ref bof_level_curves
*/
class CurveExtractor
{
public:
  /// Writes the closed curves of `tm` at the levels `isovalues` of `value_map` to `out`, level by
  /// level, and returns the past-the-end iterator.
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  /// \tparam VertexValueMap a model of `ReadablePropertyMap` from vertices to a number type
  /// \tparam ValueRange a range of `double` (a `std::vector<double>` when called by `extract_level_curves()`)
  /// \tparam OutputIterator an output iterator accepting `CGAL_bof::Closed_curve_3`
  /// \param tm the mesh
  /// \param value_map the function
  /// \param isovalues the iso-values, level 1 first
  /// \param out the output iterator
  /// \param np named parameters: `vertex_point_map`, `vertex_index_map`, `curve_statistics`, and
  ///        the model's own parameters
  template <class TriangleMesh, class VertexValueMap, class ValueRange, class OutputIterator, class NamedParameters>
  OutputIterator operator()(const TriangleMesh& tm, VertexValueMap value_map, const ValueRange& isovalues,
                            OutputIterator out, const NamedParameters& np) const;
};
