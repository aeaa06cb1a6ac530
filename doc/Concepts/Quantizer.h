// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief The vocabulary as seen by stage 7: a closed curve to one of `K` words, or to weights over them.

\cgalConcept

The concept `Quantizer` describes the vocabulary of stage 6 as seen by stage 7: it maps a closed
curve to one of `K` words (hard assignment) or to weights over the words (soft assignment). The
paper calls the words *keyshapes*.

How to swap it: `CGAL_bof::compute_bag_of_features()` and `CGAL_bof::compute_bof_distance_matrix()`
take the default model, `CGAL_bof::Keyshape_vocabulary`, directly (they use its word-space
coordinates to share work between curves). With another model, build the histogram of a shape
from `nearest()` (or `weights()`) of its curves, normalise it as stage 7 does, and compare the
histograms with `CGAL_bof::compute_distance_matrix()`. To replace the quantiser inside `bof` and the index (training,
encoding and the index file handled by the library), write a `CurveQuantizer` instead: it sees
all the curves of a model at once, as word-space coordinates.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Keyshape_vocabulary (default, built by CGAL_bof::build_keyshape_vocabulary())}
\cgalHasModelsEnd

\sa \ref bof_vocabulary, \ref bof_bag_of_features
*/
class Quantizer
{
public:
  /// The number of words `K`.
  std::size_t size() const;

  /// The index (in `0..K−1`) of the word nearest to `c`.
  std::size_t nearest(const CGAL_bof::Closed_curve_3& c) const;

  /// The soft-assignment weights of `c` over the `K` words (non-negative, summing to 1), in `out`.
  void weights(const CGAL_bof::Closed_curve_3& c, Eigen::VectorXd& out) const;
};
