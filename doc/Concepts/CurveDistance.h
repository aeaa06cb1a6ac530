// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 5: a symmetric dissimilarity between two closed curves.

\cgalConcept

The concept `CurveDistance` describes stage 5: a dissimilarity between two closed curves
(`CGAL_bof::Closed_curve_3`, normalised as stage 4 writes them), invariant to what the curves'
normalisation leaves free (translation, scale, and for the models below rotation and start point).

Requirements: the function is symmetric (`d(a, b) == d(b, a)`), non-negative, 0 for a curve and
itself; it throws `CGAL_bof::Invalid_input` for curves it cannot compare (different numbers of
samples, degenerate samples). Its call operator is `const` and may be called from several threads
at once (the collection-level stages run in parallel).

Where it is used: the ICC baseline matches the curves of two models level by level with any model
(`Icc_distance` in `Baselines/icc_distance.h`). The vocabulary, the Karcher mean and the tangent
embedding need more than a distance, an *alignment* (`align_to()`), and take
`CGAL_bof::Elastic_closed_curve_distance` itself through their `curve_distance` named parameter.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Elastic_closed_curve_distance (default: elastic shape distance, square-root velocity framework, radians)}
\cgalHasModels{CGAL_bof::L2_curve_distance (rigid-aligned L² distance, no reparametrisation; a baseline)}
\cgalHasModelsEnd

\sa \ref bof_curve_distance
*/
class CurveDistance
{
public:
  /// \name Types
  /// @{

  /// The number type of the distance (`double` in both models).
  typedef unspecified_type FT;

  /// @}

  /// \name Operations
  /// @{

  /// The distance between the closed curves `a` and `b`.
  double operator()(const CGAL_bof::Closed_curve_3& a, const CGAL_bof::Closed_curve_3& b) const;

  /// @}
};
