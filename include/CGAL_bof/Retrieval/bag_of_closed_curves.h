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
///   median of its off-diagonal entries; no label is used).
/// Every field of the configuration is also a switch of the ablation study.

#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/parameters.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_bof {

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

  /// bof-paper: the paper as read.
  static Bof_configuration paper() { return Bof_configuration(); }

  /// bof: the library's default.
  static Bof_configuration library_default()
  {
    Bof_configuration c;
    c.histogram.soft_assignment = true;
    c.histogram.number_of_level_bands = 25;
    c.histogram.normalization = Histogram_normalization::NONE;
    c.size_weight = 0.35;
    c.hks_fusion = 1;
    return c;
  }

  /// A one-line description.
  std::string describe() const
  {
    std::ostringstream s;
    s << (clustering == Clustering_method::LITERAL_KMEANS ? "literal k-means" : "tangent k-means") << ", K=" << keyshapes
      << ", PCA " << pca_dimension << ", " << restarts << " restarts, DP " << (reparametrization ? "on" : "off") << "; "
      << (histogram.soft_assignment ? "soft" : "hard") << ", " << histogram.number_of_level_bands << " level band(s), "
      << (histogram.normalization == Histogram_normalization::L1 ? "L1-normalised" : "raw counts") << (tf_idf ? ", tf-idf" : "")
      << ", size weight " << size_weight << ", level weight " << level_weight << "; " << (chi_squared ? "chi2" : "L1")
      << " distance";
    if(hks_fusion > 0) s << "; late fusion with the HKS bag of features (weight " << hks_fusion << ")";
    if(hks_fusion > 0 && hks_time_scale_range > 1) s << ", time scales searched up to " << hks_time_scale_range;
    if(hks_fusion > 0 && hks_partial_tolerance > 0) s << ", partial tolerance " << hks_partial_tolerance;
    return s.str();
  }

  /// Applies `key=value` overrides separated by ':' (keys: `k`, `pca`, `restarts`, `dp`, `bands`,
  /// `soft`, `norm` (`l1`|`none`), `tfidf`, `size`, `level`, `hks`, `hscale`, `htol`, `dist` (`l1`|`chi2`),
  /// `clustering` (`tangent`|`literal`)). Returns an empty string, or what is wrong.
  /// On an error the configuration is left as it was.
  std::string apply_overrides(const std::string& overrides)
  {
    Bof_configuration c = *this;
    const std::string error = c.apply_overrides_in_place(overrides);
    if(error.empty()) *this = c;
    return error;
  }

private:
  std::string apply_overrides_in_place(const std::string& overrides)
  {
    std::stringstream ss(overrides);
    std::string item;
    while(std::getline(ss, item, ':'))
    {
      if(item.empty()) continue;
      const std::size_t eq = item.find('=');
      if(eq == std::string::npos) return "expected key=value, got '" + item + "'";
      const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
      const bool on = v == "1" || v == "on" || v == "true";
      try
      {
        if(k == "k") keyshapes = std::stoi(v);
        else if(k == "pca") pca_dimension = std::stoi(v);
        else if(k == "restarts") restarts = std::stoi(v);
        else if(k == "dp") reparametrization = on;
        else if(k == "bands") histogram.number_of_level_bands = std::stoul(v);
        else if(k == "soft") histogram.soft_assignment = on;
        else if(k == "norm" && (v == "l1" || v == "none"))
          histogram.normalization = v == "none" ? Histogram_normalization::NONE : Histogram_normalization::L1;
        else if(k == "tfidf") tf_idf = on;
        else if(k == "size") size_weight = std::stod(v);
        else if(k == "level") level_weight = std::stod(v);
        else if(k == "hks") hks_fusion = std::stod(v);
        else if(k == "hscale") hks_time_scale_range = std::stod(v);
        else if(k == "htol") hks_partial_tolerance = std::stod(v);
        else if(k == "dist" && (v == "l1" || v == "chi2")) chi_squared = v == "chi2";
        else if(k == "clustering" && (v == "tangent" || v == "literal"))
          clustering = v == "literal" ? Clustering_method::LITERAL_KMEANS : Clustering_method::TANGENT_KMEANS;
        else return "unknown key or value '" + item + "'";
      }
      catch(const std::exception&)
      {
        return "bad value in '" + item + "'";
      }
    }
    if(keyshapes < 1 || histogram.number_of_level_bands < 1) return "k and bands must be positive";
    if(!(hks_time_scale_range >= 1) || !std::isfinite(hks_time_scale_range)) return "hscale must be a finite number >= 1";
    if(!(hks_partial_tolerance >= 0 && hks_partial_tolerance <= 1)) return "htol must be in [0, 1]";
    return std::string();
  }
};

/// \ingroup PkgCGAL_bofRetrieval
/// Work shared by several configurations on the same collection: the tangent embeddings of the
/// curves (one per alignment setting) and the HKS bag-of-features distances. Pass the same object
/// to several calls of `compute_bof_distance_matrix()` to compute them once.
struct Bof_shared_work
{
  /// Key: DP reparametrisation on/off.
  std::map<bool, Curve_tangent_embedding> embeddings;
  /// The HKS bag-of-features distance matrices computed so far; key: (time-scale range, partial
  /// tolerance).
  std::map<std::pair<double, double>, Eigen::MatrixXd> hks_distances;
};

/// \ingroup PkgCGAL_bofRetrieval
/// Timings of `compute_bof_distance_matrix()` (seconds, wall clock).
struct Bof_timings
{
  /// Tangent embedding (if computed by this call), PCA and k-means.
  double vocabulary = 0;
  /// Histograms, and the HKS bag of features for the fusion (if computed by this call).
  double descriptors = 0;
  /// Distance matrix and fusion.
  double matching = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline double median_off_diagonal(const Eigen::MatrixXd& D)
{
  std::vector<double> v;
  for(Eigen::Index i = 0; i < D.rows(); ++i)
    for(Eigen::Index j = i + 1; j < D.cols(); ++j) v.push_back(D(i, j));
  if(v.empty()) return 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2] > 0 ? v[v.size() / 2] : 1;
}

inline double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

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
  const unsigned seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const std::size_t threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), std::size_t(0));
  const internal::Progress_function progress =
      choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress_function());
  Bof_shared_work local;
  Bof_shared_work& work = shared ? *shared : local;
  Bof_timings t_local;
  Bof_timings& t = timings ? *timings : t_local;
  const Bof_configuration& cfg = configuration;

  std::vector<const Closed_curve_3*> all;
  std::vector<std::size_t> first(curves.size() + 1, 0);
  for(std::size_t m = 0; m < curves.size(); ++m)
  {
    if(curves[m].empty()) throw Invalid_input("shape " + std::to_string(m), "has no closed curve");
    first[m] = all.size();
    for(const auto& c : curves[m]) all.push_back(&c);
  }
  first[curves.size()] = all.size();

  auto t0 = std::chrono::steady_clock::now();
  const auto voc_np = parameters::number_of_keyshapes(cfg.keyshapes)
                          .pca_dimension(cfg.pca_dimension)
                          .number_of_restarts(cfg.restarts)
                          .clustering_method(cfg.clustering)
                          .size_weight(cfg.size_weight)
                          .level_weight(cfg.level_weight)
                          .random_seed(seed)
                          .number_of_threads(threads);
  Keyshape_vocabulary voc;
  if(cfg.clustering == Clustering_method::TANGENT_KMEANS)
  {
    auto it = work.embeddings.find(cfg.reparametrization);
    if(it == work.embeddings.end())
    {
      const Elastic_closed_curve_distance distance(parameters::use_reparametrization(cfg.reparametrization));
      it = work.embeddings
               .emplace(cfg.reparametrization,
                        compute_curve_tangent_embedding(all, parameters::curve_distance(distance)
                                                                 .random_seed(seed)
                                                                 .number_of_threads(threads)
                                                                 .progress_callback(progress)))
               .first;
    }
    voc = build_keyshape_vocabulary(all, it->second, voc_np);
  }
  else
    voc = build_keyshape_vocabulary(all, voc_np);
  t.vocabulary = internal::seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> h(curves.size());
  internal::parallel_for(curves.size(), threads, [&](std::size_t m) {
    std::vector<int> levels;
    for(std::size_t i = first[m]; i < first[m + 1]; ++i) levels.push_back(all[i]->level);
    h[m] = bag_of_features_from_features(
        voc.training_features.middleRows(static_cast<Eigen::Index>(first[m]), static_cast<Eigen::Index>(first[m + 1] - first[m])),
        levels, voc, cfg.histogram);
  });
  if(cfg.tf_idf) apply_tf_idf(h);
  const std::pair<double, double> hks_key(cfg.hks_time_scale_range, cfg.hks_partial_tolerance);
  if(cfg.hks_fusion > 0 && !work.hks_distances.count(hks_key))
  {
    if(bases.size() != curves.size())
      throw Invalid_input("bag of closed curves", "the fusion with the HKS bag of features needs the eigenbasis of every shape");
    const Hks_vocabulary hv = build_hks_vocabulary(bases, parameters::random_seed(seed).number_of_threads(threads));
    work.hks_distances[hks_key] = compute_hks_distance_matrix(
        bases, hv,
        parameters::time_scale_range(cfg.hks_time_scale_range).partial_tolerance(cfg.hks_partial_tolerance).number_of_threads(threads));
  }
  t.descriptors = internal::seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  Eigen::MatrixXd D =
      cfg.chi_squared
          ? compute_distance_matrix(h, parameters::histogram_distance(Chi_squared_histogram_distance()).number_of_threads(threads))
          : compute_distance_matrix(h, parameters::histogram_distance(L1_histogram_distance()).number_of_threads(threads));
  if(cfg.hks_fusion > 0)
  {
    const Eigen::MatrixXd& H = work.hks_distances.at(hks_key);
    D = D / internal::median_off_diagonal(D) + cfg.hks_fusion * H / internal::median_off_diagonal(H);
  }
  t.matching = internal::seconds_since(t0);
  return D;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_RETRIEVAL_BAG_OF_CLOSED_CURVES_H
