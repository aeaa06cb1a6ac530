// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_KEYSHAPE_VOCABULARY_H
#define CGAL_BOF_VOCABULARY_KEYSHAPE_VOCABULARY_H

/// \file Keyshape_vocabulary.h
/// Stage 6 of the pipeline: the vocabulary of "keyshapes" (the seed paper's cluster centres of the
/// closed curves of the database) and the quantisation of a curve into its words. The default
/// model of the concept `Quantizer`; built by `build_keyshape_vocabulary()`.
///
/// **Word space.** Every clustering method maps a curve c to word-space coordinates `y(c)`:
/// - `TANGENT_KMEANS` (default): `y = Pᵀ (v − m)`, v the tangent vector of c at the global mean
///   shape μ (`Curve_tangent_embedding`), P the first `pca_dimension` principal axes (default 30)
///   of the tangent vectors of the database and m their mean;
/// - `LITERAL_KMEANS` (the paper as written: "k-means implemented in MATLAB" on fixed-length
///   vectors): v the flattened normalised samples of c as extracted (no rotation, start-point or
///   reparametrisation alignment), then the same PCA (`pca_dimension(0)`: none);
/// - `ELASTIC_KMEDOIDS`: no coordinates; words are real curves (medoids) and the distance of a
///   curve to a word is the elastic distance itself.
/// Optional scale-and-position coordinates can be appended to y (`size_weight`, `level_weight`,
/// default 0: off): `w_s σ (log ℓ_rel − mean)/std` with ℓ_rel the curve length relative to the
/// square root of the mesh area (`Closed_curve_3::relative_length`), and `w_l σ (level − mean)/std`,
/// where σ² is the total variance of the shape coordinates (the mean squared distance of the
/// curves to their mean in word space), so that with a weight w the extra coordinate has w² times
/// the variance of the shape: w = 1 balances size (or level) and shape.
///
/// **Words.** k-means (k-means++ seeding, `number_of_restarts` restarts, the restart with the
/// lowest within-cluster sum of squares kept — never a label) in word space, or PAM-style
/// k-medoids on elastic distances. A keyshape is the centre mapped back to a curve:
/// `exp_μ(P c_k + m)` projected onto C and integrated (`srv_to_curve()`) for `TANGENT_KMEANS`, the
/// reshaped centre for `LITERAL_KMEANS`, the medoid for `ELASTIC_KMEDOIDS`.
///
/// **Assignment.** Hard: the nearest word. Soft: `w_k ∝ exp(−d_k² / (2 s²))` (normalised over the
/// words), s the median distance of the training curves to their nearest word.

#include <CGAL_bof/config.h>
#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>
#include <CGAL_bof/internal/kmeans.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofVocabulary
/// How the keyshapes are found (see the file documentation).
enum class Clustering_method
{
  TANGENT_KMEANS,   ///< k-means of the tangent vectors at the global mean shape, after PCA (default)
  ELASTIC_KMEDOIDS, ///< k-medoids on exact elastic distances (a sample of the curves; slow)
  LITERAL_KMEANS    ///< k-means of the flattened normalised curves (the paper as written)
};

/// \ingroup PkgCGAL_bofVocabulary
/// A vocabulary of keyshapes (see the file documentation). Built by
/// `build_keyshape_vocabulary()`; its members are public so that it can be stored and inspected.
///
/// \cgalModels `Quantizer`
class Keyshape_vocabulary
{
public:
  /// The clustering method.
  Clustering_method method = Clustering_method::TANGENT_KMEANS;
  /// Mean shape and aligner (`TANGENT_KMEANS`; the aligner is also used by `ELASTIC_KMEDOIDS`).
  Curve_tangent_embedding embedding;
  /// PCA: mean m (D) and axes P (D × d); empty P means no PCA (identity).
  Eigen::VectorXd pca_mean;
  /// See `pca_mean`.
  Eigen::MatrixXd pca_axes;
  /// Extra coordinates: weights, and the mean / standard deviation used to standardise them.
  double size_weight = 0, level_weight = 0;
  /** \var level_weight
      Weight of the level coordinate (0: off). */
  /// See `size_weight`.
  double size_mean = 0, size_std = 1, level_mean = 0, level_std = 1, shape_spread = 1;
  /** \var size_std
      Standard deviation of the log relative lengths of the training curves. */
  /** \var level_mean
      Mean level of the training curves. */
  /** \var level_std
      Standard deviation of the levels of the training curves. */
  /** \var shape_spread
      σ: the square root of the total variance of the shape coordinates, the scale of the extra coordinates. */
  /// The word centres in word space (K × dim), for the k-means methods.
  internal::Row_matrix centers;
  /// The medoids (SRVs), for `ELASTIC_KMEDOIDS`.
  std::vector<Srv_matrix> medoids;
  /// The bandwidth of the soft assignment.
  double soft_bandwidth = 1;
  /// The keyshapes as curves (one per word).
  std::vector<Closed_curve_3> keyshapes;
  /// Within-cluster sum of squared distances of the training curves (the criterion of the restarts).
  double dispersion = 0;
  /// The word-space coordinates of the training curves (N × dim, k-means methods), in input order,
  /// so that the database need not be embedded twice.
  internal::Row_matrix training_features;
  /// The nearest word of each training curve.
  std::vector<int> training_words;

  /// Number of words K.
  std::size_t size() const
  {
    return method == Clustering_method::ELASTIC_KMEDOIDS ? medoids.size() : static_cast<std::size_t>(centers.rows());
  }

  /// Dimension of the word space (0 for `ELASTIC_KMEDOIDS`).
  Eigen::Index dimension() const { return centers.cols(); }

  /// The word-space coordinates of a curve (k-means methods), with the caller's workspace.
  Eigen::RowVectorXd features(const Closed_curve_3& c, Elastic_alignment_workspace& ws) const;

  /// Word-space coordinates of many curves, one row each (k-means methods).
  template <class CurveRange>
  internal::Row_matrix features(const CurveRange& curves, std::size_t threads = 0,
                                const internal::Progress_function& progress = internal::Progress_function()) const
  {
    return features_of_pointers(internal::curve_pointers(curves), threads, progress);
  }

  /// Squared distances of a curve to every word: Euclidean in word space, or squared elastic
  /// distances for `ELASTIC_KMEDOIDS`.
  Eigen::VectorXd squared_word_distances(const Closed_curve_3& c, Elastic_alignment_workspace& ws) const;

  /// Squared distances of word-space coordinates `y` to every word.
  Eigen::VectorXd squared_word_distances(const Eigen::RowVectorXd& y) const;

  /// The nearest word of a curve.
  std::size_t nearest(const Closed_curve_3& c) const;

  /// The soft-assignment weights (sum 1) from the squared distances to the words.
  Eigen::VectorXd soft_weights(const Eigen::VectorXd& squared_distances) const;

  /// The soft-assignment weights of a curve (sum 1).
  void weights(const Closed_curve_3& c, Eigen::VectorXd& out) const;

  /// \cond SKIP_IN_MANUAL
  // The vector before PCA: tangent vector (TANGENT_KMEANS) or flattened samples (LITERAL_KMEANS).
  void raw_vector(const Closed_curve_3& c, Eigen::VectorXd& v, Elastic_alignment_workspace& ws) const;

  static Eigen::VectorXd literal_vector(const Closed_curve_3& c);

  double log_size(const Closed_curve_3& c) const { return std::log(std::max(1e-12, c.relative_length)); }

  Eigen::RowVectorXd project(const Eigen::VectorXd& v, const Closed_curve_3& c) const;

  internal::Row_matrix project_rows(const internal::Row_matrix& raw, const std::vector<const Closed_curve_3*>& cs) const;
  /// \endcond

private:
  // The body of the range overload of `features()`, on pointers to the curves.
  internal::Row_matrix features_of_pointers(const std::vector<const Closed_curve_3*>& cs, std::size_t threads,
                                            const internal::Progress_function& progress) const;
};

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Vocabulary/internal/Keyshape_vocabulary_impl.h>
#endif

#endif // CGAL_BOF_VOCABULARY_KEYSHAPE_VOCABULARY_H
