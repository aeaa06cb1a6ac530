// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VOCABULARY_BUILD_KEYSHAPE_VOCABULARY_H
#define CGAL_BOF_VOCABULARY_BUILD_KEYSHAPE_VOCABULARY_H

/// \file build_keyshape_vocabulary.h
/// Stage 6 entry point: `build_keyshape_vocabulary()` (the method is described in
/// `Keyshape_vocabulary.h`). The vocabulary size K is not given by the paper ("several runs with
/// different numbers of representative vectors"); the default K = 32 is within the range where
/// the measured retrieval scores do not depend on K (16–64, findings.md §2). No class label is
/// ever used: among the restarts the one of lowest within-cluster dispersion is kept, not the
/// one with the best retrieval score (which the paper's "we select the final clustering giving
/// the best results" suggests, an optimistic transductive protocol).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Vocabulary/Curve_tangent_embedding.h>
#include <CGAL_bof/Vocabulary/Keyshape_vocabulary.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL_bof {

namespace internal {

// Keyshape curve from samples x (3 x T): centred, unit length, as every curve of the library.
CGAL_BOF_INLINE Closed_curve_3 normalized_curve(Srv_matrix x);

CGAL_BOF_INLINE Srv_matrix unflatten(const Eigen::VectorXd& v);

// Principal axes (D x d) of the rows of X around their mean; axis signs fixed (largest entry > 0).
CGAL_BOF_INLINE void principal_axes(const Row_matrix& X, Eigen::Index d, Eigen::VectorXd& mean, Eigen::MatrixXd& axes);

CGAL_BOF_INLINE double median_of(std::vector<double> v);

// The named parameters of `build_keyshape_vocabulary()`.
struct Keyshape_vocabulary_options
{
  Clustering_method method = Clustering_method::TANGENT_KMEANS;
  int number_of_keyshapes = 32;
  int number_of_restarts = 10;
  int number_of_iterations = 100;
  Eigen::Index pca_dimension = 30;
  std::uint64_t seed = 0;
  std::size_t number_of_threads = 0;
  double size_weight = 0, level_weight = 0;
  std::size_t karcher_sample_size = 500; // of the k-medoids sample
};

// The body of `build_keyshape_vocabulary()` with a given embedding, on pointers to the curves.
CGAL_BOF_INLINE Keyshape_vocabulary build_keyshape_vocabulary_of_pointers(const std::vector<const Closed_curve_3*>& cs,
                                                                          const Curve_tangent_embedding& embedding,
                                                                          const Keyshape_vocabulary_options& o);

} // namespace internal

/// \ingroup PkgCGAL_bofVocabulary
/// Builds the vocabulary of `curves` (a range of `Closed_curve_3` or of pointers to them) reusing a
/// tangent embedding already computed for the same curves (`compute_curve_tangent_embedding()`),
/// so that several vocabularies can share the expensive alignment of every curve to the mean.
/// The named parameters are those of the other overload.
template <class CurveRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Keyshape_vocabulary build_keyshape_vocabulary(const CurveRange& curves, const Curve_tangent_embedding& embedding,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::vector<const Closed_curve_3*> cs = internal::curve_pointers(curves);
  internal::Keyshape_vocabulary_options o;
  o.method = choose_parameter(get_parameter(np, internal_np::clustering_method), Clustering_method::TANGENT_KMEANS);
  o.number_of_keyshapes = choose_parameter(get_parameter(np, internal_np::number_of_keyshapes), 32);
  o.number_of_restarts = choose_parameter(get_parameter(np, internal_np::number_of_restarts), 10);
  o.number_of_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 100);
  o.pca_dimension = static_cast<Eigen::Index>(choose_parameter(get_parameter(np, internal_np::pca_dimension), 30));
  o.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  o.number_of_threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  o.size_weight = choose_parameter(get_parameter(np, internal_np::size_weight), 0.0);
  o.level_weight = choose_parameter(get_parameter(np, internal_np::level_weight), 0.0);
  o.karcher_sample_size = choose_parameter(get_parameter(np, internal_np::karcher_sample_size), std::size_t(500));
  return internal::build_keyshape_vocabulary_of_pointers(cs, embedding, o);
}

/// \ingroup PkgCGAL_bofVocabulary
/// Builds the vocabulary of keyshapes of `curves` (a range of `Closed_curve_3` or of pointers to
/// them: all the curves of the database). See `Keyshape_vocabulary.h` for the method.
///
/// \param curves the curves of the database
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `number_of_keyshapes` | K (0: no words, only the embedding, the PCA and `training_features`, for a `CurveQuantizer` of one's own; k-means methods) | `int` | `32` |
/// | `clustering_method` | how the keyshapes are found | `Clustering_method` | `TANGENT_KMEANS` |
/// | `pca_dimension` | principal components kept (0: none) | `int` | `30` |
/// | `number_of_restarts` | k-means(++)/k-medoids restarts | `int` | `10` |
/// | `number_of_iterations` (CGAL's) | Lloyd / alternation iterations per restart | `int` | `100` |
/// | `size_weight`, `level_weight` | weights of the scale-and-position coordinates | `double` | `0`, `0` |
/// | `karcher_sample_size` | curves of the Karcher-mean sample (and of the k-medoids sample) | `std::size_t` | `500` |
/// | `curve_distance` | the aligner / elastic distance | `Elastic_closed_curve_distance` | `Elastic_closed_curve_distance()` |
/// | `random_seed` (CGAL's) | every random choice | `unsigned int` | `0` |
/// | `number_of_threads` | threads (0: all cores); the result does not depend on it | `std::size_t` | `0` |
/// | `progress_callback` | (done, total) while the curves are aligned | `std::function<void(std::size_t, std::size_t)>` | none |
/// \throws Invalid_input for an empty range or a bad curve
template <class CurveRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Keyshape_vocabulary build_keyshape_vocabulary(const CurveRange& curves, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Clustering_method method = choose_parameter(get_parameter(np, internal_np::clustering_method), Clustering_method::TANGENT_KMEANS);
  if(method == Clustering_method::TANGENT_KMEANS)
    return build_keyshape_vocabulary(curves, compute_curve_tangent_embedding(curves, np), np);
  Curve_tangent_embedding none;
  none.distance = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  return build_keyshape_vocabulary(curves, none, np);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Vocabulary/internal/build_keyshape_vocabulary_impl.h>
#endif

#endif // CGAL_BOF_VOCABULARY_BUILD_KEYSHAPE_VOCABULARY_H
