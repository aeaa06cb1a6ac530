// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief Stage 8: a symmetric dissimilarity between two histograms (bag-of-features descriptors).

\cgalConcept

The concept `HistogramDistance` describes the dissimilarity of two descriptors (bag-of-features
histograms) used by stage 8 to fill the distance matrix.

A model is passed with the named parameter `histogram_distance` to
`CGAL_bof::compute_distance_matrix()` and `CGAL_bof::compute_cross_distance_matrix()`, which
accept in fact any callable `double(const D&, const D&)` on their descriptor type `D`. It is
copied, and its call operator is called from several threads at once: it must be `const` and
free of shared mutable state. A NaN or infinite result is reported as `CGAL_bof::Numerical_error`
(the models below report a histogram with a NaN or infinite bin so themselves).

Requirements: symmetric, non-negative, 0 for equal histograms. `Histogram` is any random-access
range of numbers with `size()` and `operator[]` (`std::vector<double>`, `std::vector<float>`,
`Eigen::VectorXd`, `std::array<double, n>`, ...); histograms of different sizes are an error
(`CGAL_bof::Invalid_input`). The χ² and intersection models assume non-negative entries.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::L1_histogram_distance (default)}
\cgalHasModels{CGAL_bof::L2_histogram_distance}
\cgalHasModels{CGAL_bof::Chi_squared_histogram_distance}
\cgalHasModels{CGAL_bof::Histogram_intersection_distance}
\cgalHasModelsEnd

\sa \ref bof_bag_of_features, \ref bof_retrieval
*/
class HistogramDistance
{
public:
  /// The distance between the histograms `a` and `b` (same size).
  template <class Histogram1, class Histogram2>
  double operator()(const Histogram1& a, const Histogram2& b) const;
};
