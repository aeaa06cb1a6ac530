// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stages 6–7 inside a trained method: the curves of one model, as word-space coordinates,
to its fixed-length curve histogram.

\cgalConcept

The concept `CurveQuantizer` is the stage of `CGAL_bof::Bof_encoder` between the embedding of the
curves (tangent vectors at the mean shape, projected on the principal axes, plus the size and level
coordinates: `CGAL_bof::Keyshape_vocabulary::features()`) and the tf-idf weights, the scaling and
the HKS fusion. It is trained once on the rows of every training curve, then maps the rows of one
model's curves and their levels (1 … L) to `dimension()` finite values, compared by the index
with the L1 distance. Its trained state is written into the index file by `write()` and restored
by `read()`, which throws on bad data (the index then refuses the file, naming the reason).
`histogram()` is `const` and called from several threads at once; the model is copyable
(`CGAL_bof::Curve_quantizer` trains and reads copies of a prototype).

Unlike `Quantizer` (the vocabulary as seen curve by curve), a `CurveQuantizer` sees all the curves
of a model at once, so encodings that are not histograms of words fit it too: VLAD
(`CGAL_bof::Vlad_quantizer`; `examples/user_curve_quantizer.cpp` writes its own), Fisher vectors
(`CGAL_bof::Fisher_vector_quantizer`), per-band vocabularies (`CGAL_bof::Per_level_band_quantizer`),
pyramids over the levels (`CGAL_bof::Level_pyramid_quantizer`). `Quantizer_training::models` tells a
model which training rows belong to which model (the library's methods always set it), which
`CGAL_bof::Stacked_curve_quantizer` uses to balance its parts.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Keyshape_quantizer (default: k-means words, soft or hard votes per level band)}
\cgalHasModels{CGAL_bof::Vlad_quantizer (VLAD vectors; `enc=vlad`)}
\cgalHasModels{CGAL_bof::Fisher_vector_quantizer (Fisher vectors of a diagonal Gaussian mixture; `enc=fisher`)}
\cgalHasModels{CGAL_bof::Stacked_curve_quantizer (several side by side, balanced by medians; `enc=words+fisher`, `enc=words+vlad`)}
\cgalHasModels{CGAL_bof::Level_pyramid_quantizer (one vocabulary's histograms at 1, 5 and 25 level bands; `enc=pyramid`)}
\cgalHasModels{CGAL_bof::Per_level_band_quantizer (a vocabulary per band of levels; `enc=bandwords`)}
\cgalHasModels{CGAL_bof::Level_spread_quantizer (a banded quantiser's votes spread along the levels by a Gaussian; `lsigma`)}
\cgalHasModels{CGAL_bof::Level_pair_quantizer (co-occurrences of the words of neighbouring levels; `enc=pairs`, `enc=words+pairs`)}
\cgalHasModels{CGAL_bof::Curve_quantizer (type-erased: any model, chosen at run time)}
\cgalHasModelsEnd

\sa \ref bof_index, \ref bof_bag_of_features
*/
class CurveQuantizer
{
public:
  /// Learns from the word-space coordinates of every training curve (one row each) and their levels.
  void train(const CGAL_bof::Curve_coordinates& training, const std::vector<int>& levels,
             const CGAL_bof::Quantizer_training& how);

  /// The length of the histogram.
  std::size_t dimension() const;

  /// The histogram of one model's curves: `dimension()` finite values.
  Eigen::VectorXd histogram(const CGAL_bof::Curve_coordinates& curves, const std::vector<int>& levels) const;

  /// Writes the trained state.
  void write(std::ostream& out) const;

  /// Restores what `write()` wrote; throws a `std::exception` on bad data.
  void read(std::istream& in);
};
