// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 2: the feature points (extremities) of a triangle mesh from its eigenbasis.

\cgalConcept

The concept `FeatureDetector` describes stage 2: it finds the feature points (extremities) of a
triangle mesh from its Laplace–Beltrami eigenbasis. The mapping function of stage 3 is the
distance to the nearest feature point, so the detector decides where the level curves start.

A model is passed with the named parameter `feature_detector` to
`CGAL_bof::detect_feature_points()`, and so to `CGAL_bof::extract_shape_curves()`, which forward
their whole named-parameter pack to the detector. It is copied; its call operator is `const`.

Requirements on the output: vertex descriptors of `tm`, without repetition. Stage 3 needs at
least one feature point and a non-constant mapping function, hence in practice at least two
distinct points: the default model always returns at least two (the farthest pair first).

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Diffusion_extremity_detector (default)}
\cgalHasModelsEnd

\sa \ref bof_feature_points
*/
class FeatureDetector
{
public:
  /// Writes the feature points of `tm` (its `vertex_descriptor`s) to `out` and returns the
  /// past-the-end iterator.
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  /// \tparam OutputIterator an output iterator accepting `boost::graph_traits<TriangleMesh>::vertex_descriptor`
  /// \param tm the mesh
  /// \param basis the eigenbasis of `tm`; row `r` belongs to the vertex of index `r` in the
  ///        `vertex_index_map` of `np`
  /// \param out the output iterator
  /// \param np the named parameters given to `detect_feature_points()`: at least
  ///        `vertex_point_map` and `vertex_index_map` must be honoured
  template <class TriangleMesh, class OutputIterator, class NamedParameters>
  OutputIterator operator()(const TriangleMesh& tm, const CGAL_bof::Laplace_beltrami_eigenbasis& basis,
                            OutputIterator out, const NamedParameters& np) const;
};
