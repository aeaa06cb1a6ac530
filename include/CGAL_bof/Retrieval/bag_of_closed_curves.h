// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_BAG_OF_CLOSED_CURVES_H
#define CGAL_BOF_RETRIEVAL_BAG_OF_CLOSED_CURVES_H

/// \file bag_of_closed_curves.h
/// Stages 6–8 for a whole collection: from the closed curves (and eigenbases) of N shapes to the
/// N × N matrix of bag-of-features distances, under a named configuration.
///
/// Two named configurations (`Bof_configuration`):
/// - `Bof_configuration::paper()` — **bof-paper**, the paper as read (algorithms.md §6): one
///   vocabulary of K = 32 keyshapes (tangent-space k-means at the global mean shape, PCA 30,
///   10 restarts), each curve voting for its nearest keyshape, the histogram normalised by the
///   number of curves, L1 distance. It is the reproduction of the paper.
/// - `Bof_configuration::library_default()` — **bof**, the library's default, the best principled
///   configuration found on `shrec10_nonrigid` (ablation in the README): the same vocabulary, soft
///   votes, a spatially sensitive histogram over 25 level bands (one per level: the position of a
///   curve between the centre and the extremities counts), raw counts (the number of curves, the
///   strongest cue, is kept), the curve size relative to √area as a coordinate of the curve's word
///   (`size_weight` 0.35), L1 distance; then a late fusion with the bag of heat kernel signatures:
///   `D = D_curves / median(D_curves) + D_hks / median(D_hks)` (each distance normalised by the
///   median of its off-diagonal entries; no label is used). Its curves are aligned to the mean
///   shape with the warp of the best seed candidate refined (`polish=best`) instead of every
///   candidate (bof-paper's): half the encoding time, scores within 0.001.
/// Every field of the configuration is also a switch of the ablation study.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Curve_distance/Curve_aligner.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>
#include <CGAL_bof/internal/median_off_diagonal.h>
#include <CGAL_bof/parameters.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofRetrieval
/// How a bag of closed curves encodes a model's curves (`enc=` of `Bof_configuration`). Every
/// encoding sees the curves' word-space coordinates (`Keyshape_vocabulary::features()`) and levels.
enum class Curve_encoding
{
  WORDS,           ///< `words`: the histogram of the K keyshapes (`Keyshape_quantizer`, the default)
  VLAD,            ///< `vlad`: VLAD vectors (`Vlad_quantizer`)
  FISHER,          ///< `fisher`: Fisher vectors (`Fisher_vector_quantizer`)
  WORDS_AND_VLAD,  ///< `words+vlad`: both, stacked by medians (`Stacked_curve_quantizer`)
  WORDS_AND_FISHER, ///< `words+fisher`: both, stacked by medians
  PYRAMID,          ///< `pyramid`: the words at 1, 5 and `bands` level bands (`Level_pyramid_quantizer`)
  BAND_WORDS,       ///< `bandwords`: `enck` words per each of `encbands` bands of levels (`Per_level_band_quantizer`)
  PAIRS,            ///< `pairs`: co-occurrences of the `enck` words of neighbouring levels (`Level_pair_quantizer`)
  WORDS_AND_PAIRS   ///< `words+pairs`: the words' histogram and the pairs, stacked by medians
};

/// \ingroup PkgCGAL_bofRetrieval
/// A configuration of the bag of closed curves (see the file documentation).
struct Bof_configuration
{
  /// Clustering method of the vocabulary.
  Clustering_method clustering = Clustering_method::TANGENT_KMEANS;
  /// Vocabulary size K, PCA dimension, k-means restarts.
  int keyshapes = 32, pca_dimension = 30, restarts = 10;
  /** \var pca_dimension
      Principal components kept before k-means (0: no PCA). */
  /** \var restarts
      k-means restarts (the one of lowest within-cluster dispersion is kept). */
  /// DP reparametrisation in the alignment of the curves to the mean shape.
  bool reparametrization = true;
  /// Refine the warp of every seed candidate of the alignment to the mean shape (`polish=each`,
  /// default) or of the best DP candidate only (`polish=best`; `Elastic_curve_distance_options::polish_every_candidate`).
  bool polish_every_candidate = true;
  /// Histogram options (assignment, level bands, normalisation).
  Bag_of_features_options histogram;
  /// Inverse-document-frequency reweighting of the histograms.
  bool tf_idf = false;
  /// Weights of the size (relative length) and level coordinates of the curves' words.
  double size_weight = 0, level_weight = 0;
  /** \var level_weight
      Weight of the level coordinate of the curves' words (0: off). */
  /// Weight of the HKS bag of features in the late fusion (0: no fusion).
  double hks_fusion = 0;
  /// Largest time scale searched by the HKS distance of the fusion (1: none; see
  /// `compute_hks_distance_matrix()`).
  double hks_time_scale_range = 1;
  /// Tolerance γ of the HKS distance of the fusion for a missing part (0: none; see
  /// `Hks_scale_search_distance`).
  double hks_partial_tolerance = 0;
  /// Histogram distance: chi-squared instead of L1.
  bool chi_squared = false;
  /// The encoding of the curves (`enc`): the words' histogram, VLAD or Fisher vectors, or the
  /// words' histogram stacked with either (see `Curve_encoding`).
  Curve_encoding encoding = Curve_encoding::WORDS;
  /// Words of the VLAD, mixture components of the Fisher encoding, words per band of
  /// `bandwords`, or words of the pairs (`enck`).
  int encoding_components = 16;
  /// Level bands of the VLAD, Fisher or pair vectors, or bands of levels with a vocabulary of
  /// their own of `bandwords` (`encbands`).
  std::size_t encoding_level_bands = 1;
  /// Spread of each curve's vote in the words' histogram along the levels, in levels (`lsigma`;
  /// 0: none, a curve votes in its band only; `Level_spread_quantizer`). For `enc=words`,
  /// `words+vlad`, `words+fisher` and `words+pairs` (the words part).
  double level_spread = 0;
  /// Weight of the VLAD, Fisher or pair vectors stacked with the words' histogram (`encw`), each part
  /// divided by the median distance of the training models (`Stacked_curve_quantizer`).
  double encoding_weight = 1;

  /// bof-paper: the paper as read.
  static Bof_configuration paper() { return Bof_configuration(); }

  /// bof: the library's default.
  static Bof_configuration library_default();

  /// A one-line description.
  std::string describe() const;

  /// The alignment of the curves to the mean shape: the aligner of the tangent embedding and
  /// its key in `Bof_shared_work::embeddings`.
  Elastic_closed_curve_distance embedding_aligner() const;
  /// See `embedding_aligner()`.
  std::pair<bool, bool> embedding_key() const { return {reparametrization, polish_every_candidate}; }

  /// Applies `key=value` overrides separated by ':' (keys: `k`, `pca`, `restarts`, `dp`, `polish` (`each`|`best`), `bands`,
  /// `soft`, `norm` (`l1`|`none`), `tfidf`, `size`, `level`, `hks`, `hscale`, `htol`, `dist` (`l1`|`chi2`),
  /// `clustering` (`tangent`|`literal`), `enc` (`words`|`vlad`|`fisher`|`words+vlad`|`words+fisher`|`pyramid`|`bandwords`|`pairs`|`words+pairs`),
  /// `enck`, `encbands`, `encw`, `lsigma`). Returns an empty string, or what is wrong.
  /// On an error the configuration is left as it was.
  std::string apply_overrides(const std::string& overrides);

private:
  std::string apply_overrides_in_place(const std::string& overrides);
};

/// \ingroup PkgCGAL_bofRetrieval
/// Work shared by several configurations on the same collection: the tangent embeddings of the
/// curves (one per alignment setting) and the HKS bag-of-features distances. Pass the same object
/// to several calls of `compute_bof_distance_matrix()` to compute them once.
struct Bof_shared_work
{
  /// Key: (DP reparametrisation, warp of every candidate refined) of the alignment
  /// (`Bof_configuration::embedding_key()`).
  std::map<std::pair<bool, bool>, Curve_tangent_embedding> embeddings;
  /// The HKS bag-of-features distance matrices computed so far; key: (time-scale range, partial
  /// tolerance).
  std::map<std::pair<double, double>, Eigen::MatrixXd> hks_distances;
};

/// \ingroup PkgCGAL_bofRetrieval
/// Timings of `compute_bof_distance_matrix()` (seconds, wall clock).
struct Bof_timings
{
  /// Tangent embedding (if computed by this call), PCA, k-means and the curve histograms.
  double vocabulary = 0;
  /// The HKS bag of features for the fusion (if computed by this call).
  double descriptors = 0;
  /// Distance matrix and fusion.
  double matching = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of `compute_bof_distance_matrix()`.
struct Bof_distance_matrix_options
{
  unsigned seed = 0;
  std::size_t number_of_threads = 0;
  Progress_function progress;
  Curve_aligner aligner; // if set, the tangent embedding's aligner (not shared through Bof_shared_work)
  Curve_quantizer quantizer; // if set, replaces the k-means words and the votes (trained, then in Bof_curve_training)
};

// What the curve half of a configuration learns from a collection: the vocabulary, the histogram
// of every shape (tf-idf applied) and the tf-idf weights (empty without tf-idf).
struct Bof_curve_training
{
  Keyshape_vocabulary vocabulary; // without words when a quantiser of one's own is used
  Curve_quantizer quantizer;      // that quantiser, trained (empty otherwise)
  std::vector<Eigen::VectorXd> histograms;
  Eigen::VectorXd tf_idf_weights;
};

// The quantiser of a configuration's encoding (empty for `Curve_encoding::WORDS`: the words of
// the vocabulary and its votes).
CGAL_BOF_INLINE Curve_quantizer encoding_quantizer(const Bof_configuration& configuration);

// The vocabulary and the histograms of the shapes whose curves are `curves[i]` (shared by
// `compute_bof_distance_matrix()` and the index's `Bof_encoder`).
CGAL_BOF_INLINE Bof_curve_training train_bof_curves(const std::vector<const std::vector<Closed_curve_3>*>& curves,
                                                    const Bof_configuration& configuration,
                                                    const Bof_distance_matrix_options& o, Bof_shared_work& work);

// The body of `compute_bof_distance_matrix()`.
CGAL_BOF_INLINE Eigen::MatrixXd compute_bof_distance_matrix_with_options(const std::vector<std::vector<Closed_curve_3>>& curves,
                                                                         const std::vector<const Laplace_beltrami_eigenbasis*>& bases,
                                                                         const Bof_configuration& configuration,
                                                                         const Bof_distance_matrix_options& o,
                                                                         Bof_shared_work* shared, Bof_timings* timings);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofRetrieval
/// The N × N bag-of-features distance matrix of a collection of shapes under a configuration.
///
/// \param curves `curves[i]` holds the closed curves of shape i (`extract_shape_curves()`)
/// \param bases `bases[i]` points to the eigenbasis of shape i (needed only when
///        `configuration.hks_fusion > 0`; may be empty otherwise)
/// \param configuration the method: `Bof_configuration::paper()` (bof-paper),
///        `Bof_configuration::library_default()` (bof), or any variant of them
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `random_seed` (CGAL's) | every random choice | `unsigned int` | `0` |
/// | `number_of_threads` | threads (0: all cores); the result does not depend on it | `std::size_t` | `0` |
/// | `progress_callback` | (done, total) while the curves are aligned | `std::function<void(std::size_t, std::size_t)>` | none |
/// \param shared optional work shared between calls (see `Bof_shared_work`)
/// \param timings optional output of the timings
/// \throws Invalid_input if a shape has no curve, or the bases are missing for the fusion
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Eigen::MatrixXd compute_bof_distance_matrix(const std::vector<std::vector<Closed_curve_3>>& curves,
                                            const std::vector<const Laplace_beltrami_eigenbasis*>& bases,
                                            const Bof_configuration& configuration,
                                            const NamedParameters& np = CGAL::parameters::default_values(),
                                            Bof_shared_work* shared = nullptr, Bof_timings* timings = nullptr)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::Bof_distance_matrix_options o;
  o.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  o.number_of_threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  o.progress = choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress_function());
  return internal::compute_bof_distance_matrix_with_options(curves, bases, configuration, o, shared, timings);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Retrieval/internal/bag_of_closed_curves_impl.h>
#endif

#endif // CGAL_BOF_RETRIEVAL_BAG_OF_CLOSED_CURVES_H
