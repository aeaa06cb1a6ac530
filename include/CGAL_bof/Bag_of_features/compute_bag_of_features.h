// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_COMPUTE_BAG_OF_FEATURES_H
#define CGAL_BOF_BAG_OF_FEATURES_COMPUTE_BAG_OF_FEATURES_H

/// \file compute_bag_of_features.h
/// Stage 7 of the pipeline: the histogram of keyshapes of one shape.
///
/// Each curve of the shape votes for its nearest keyshape (hard assignment, the paper), or for
/// every keyshape with the soft weights of the vocabulary (`soft_assignment`). The histogram has
/// K bins, or K × B bins with `number_of_level_bands` B > 1: a *spatially sensitive* bag (in the
/// spirit of ShapeGoogle's spatially sensitive bags of features) where the vote of a curve of
/// level ℓ goes to the bins of band `b = ⌊(ℓ − 1) B / L⌋` (L = `number_of_levels`), bin index
/// `b K + k`: the position of a curve along the mapping function (from the centre of the shape to
/// its extremities) then counts as well as its shape.
///
/// Normalisation (`histogram_normalization`): `L1` (the paper: "normalize the features vector by
/// the sum of occurrences of all terms", the histogram sums to 1) or `NONE` (raw counts: the
/// number of curves, which the L1 normalisation throws away, is the strongest single cue on
/// articulated shapes, findings.md §2). `apply_tf_idf()` reweights a set of histograms by the
/// inverse document frequency of their bins.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Vocabulary/Keyshape_vocabulary.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofBagOfFeatures
/// How a histogram is normalised (see the file documentation).
enum class Histogram_normalization
{
  L1,  ///< divide by the number of curves: the histogram sums to 1 (default, the paper)
  NONE ///< raw (soft) counts
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The options of a bag of features (the named parameters of `compute_bag_of_features()`).
struct Bag_of_features_options
{
  /// Soft assignment (`soft_assignment`, default `false`: hard, the nearest keyshape).
  bool soft_assignment = false;
  /// B (`number_of_level_bands`, default 1).
  std::size_t number_of_level_bands = 1;
  /// L (`number_of_levels`, default 25), to map levels to bands.
  std::size_t number_of_levels = 25;
  /// `histogram_normalization`, default `L1`.
  Histogram_normalization normalization = Histogram_normalization::L1;

  /// The options read from named parameters.
  template <class NamedParameters>
  static Bag_of_features_options from(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Bag_of_features_options o;
    o.soft_assignment = choose_parameter(get_parameter(np, internal_np::soft_assignment), o.soft_assignment);
    o.number_of_level_bands = choose_parameter(get_parameter(np, internal_np::number_of_level_bands), o.number_of_level_bands);
    o.number_of_levels = choose_parameter(get_parameter(np, internal_np::number_of_levels), o.number_of_levels);
    o.normalization = choose_parameter(get_parameter(np, internal_np::histogram_normalization), o.normalization);
    if(o.number_of_level_bands == 0 || o.number_of_levels == 0)
      throw Invalid_input("bag of features", "number_of_level_bands and number_of_levels must be positive");
    return o;
  }

  /// The band of a curve of level `level` (1-based; levels outside 1..L are clamped).
  std::size_t band(int level) const
  {
    const std::size_t l = static_cast<std::size_t>(std::max(1, std::min<int>(level, static_cast<int>(number_of_levels))));
    return std::min(number_of_level_bands - 1, (l - 1) * number_of_level_bands / number_of_levels);
  }
};

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The histogram of a shape from, for each of its curves, the squared distances to the K words
/// (`Keyshape_vocabulary::squared_word_distances()`) and the level of the curve.
CGAL_BOF_INLINE Eigen::VectorXd bag_of_features_from_word_distances(const std::vector<Eigen::VectorXd>& squared_distances,
                                                                    const std::vector<int>& levels,
                                                                    const Keyshape_vocabulary& vocabulary,
                                                                    const Bag_of_features_options& o);

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The histogram of a shape from the word-space coordinates of its curves (one row each, k-means
/// vocabularies; for example the rows of `Keyshape_vocabulary::training_features`) and their levels.
CGAL_BOF_INLINE Eigen::VectorXd bag_of_features_from_features(const internal::Row_matrix& features, const std::vector<int>& levels,
                                                              const Keyshape_vocabulary& vocabulary,
                                                              const Bag_of_features_options& o);

/// \ingroup PkgCGAL_bofBagOfFeatures
/// The bag of features of a shape given by its curves (a range of `Closed_curve_3` or of pointers).
///
/// \param curves the closed curves of the shape (`extract_shape_curves()`)
/// \param vocabulary the keyshapes (`build_keyshape_vocabulary()`)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `soft_assignment` | soft votes instead of the nearest keyshape | `bool` | `false` |
/// | `number_of_level_bands` | B | `std::size_t` | `1` |
/// | `number_of_levels` | L | `std::size_t` | `25` |
/// | `histogram_normalization` | `L1` or `NONE` | `Histogram_normalization` | `L1` |
template <class CurveRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::VectorXd compute_bag_of_features(const CurveRange& curves, const Keyshape_vocabulary& vocabulary,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  const Bag_of_features_options o = Bag_of_features_options::from(np);
  Elastic_alignment_workspace ws;
  std::vector<Eigen::VectorXd> d;
  std::vector<int> levels;
  for(const auto& c : curves)
  {
    const Closed_curve_3& curve = internal::curve_ref(c);
    d.push_back(vocabulary.squared_word_distances(curve, ws));
    levels.push_back(curve.level);
  }
  return bag_of_features_from_word_distances(d, levels, vocabulary, o);
}

/// \ingroup PkgCGAL_bofBagOfFeatures
/// Reweights a set of histograms (the database) by the inverse document frequency of their bins:
/// `h_k ← h_k · log(N / df_k)`, df_k the number of histograms in which bin k is *present*, that is
/// holds more than 5% of the mean bin value of that histogram (with hard counts and fewer votes
/// than 20 per bin on average: any vote; with soft votes, the tails of the Gaussian weights do not
/// count), N the number of histograms; a bin present everywhere gets weight 0.
/// Returns the weights, to apply the same reweighting to queries.
/// \throws Invalid_input if the histograms have different sizes or a NaN or infinite bin (the
///         histograms are then left unchanged)
CGAL_BOF_INLINE Eigen::VectorXd apply_tf_idf(std::vector<Eigen::VectorXd>& histograms);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Bag_of_features/internal/compute_bag_of_features_impl.h>
#endif

#endif // CGAL_BOF_BAG_OF_FEATURES_COMPUTE_BAG_OF_FEATURES_H
