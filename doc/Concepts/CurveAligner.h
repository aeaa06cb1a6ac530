// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 6 (the tangent embedding of the vocabulary): the alignment of one closed curve onto
another, in the square-root velocity (SRV) representation.

\cgalConcept

The concept `CurveAligner` describes what the Karcher mean, the tangent embedding
(`CGAL_bof::Curve_tangent_embedding`) and `CGAL_bof::Bof_encoder` need from a curve distance: the
moving curve, aligned. `align_to()` writes at least `out.aligned_srv` (3 × T, unit norm, on the
closed-curve manifold: the log map is taken from the target to it) and `out.distance` (radians, in
[0, π]); the other fields of `CGAL_bof::Curve_alignment` are informative. It is `const` and is
called from several threads at once, each with its own workspace (which a model may ignore).

A model is passed to `compute_curve_tangent_embedding()` as its `curve_distance` named parameter,
or wrapped in a `CGAL_bof::Curve_aligner` and given to `CGAL_bof::Bof_stages` to make a method of
the index with that aligner (`examples/user_curve_aligner.cpp`).

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Elastic_closed_curve_distance (default: rotation, start point and reparametrisation)}
\cgalHasModels{CGAL_bof::Curve_aligner (type-erased: any model, chosen at run time)}
\cgalHasModelsEnd

\sa \ref bof_curve_distance, \ref bof_index
*/
class CurveAligner
{
public:
  /// Aligns the moving SRV `q` onto `target` (both 3 × T, the same T, unit norm) into `out`.
  void align_to(const CGAL_bof::Srv_matrix& target, const CGAL_bof::Srv_matrix& q, CGAL_bof::Curve_alignment& out,
                CGAL_bof::Elastic_alignment_workspace& ws) const;
};
