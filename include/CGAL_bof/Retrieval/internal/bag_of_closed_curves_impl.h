// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_INTERNAL_BAG_OF_CLOSED_CURVES_IMPL_H
#define CGAL_BOF_RETRIEVAL_INTERNAL_BAG_OF_CLOSED_CURVES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Retrieval/bag_of_closed_curves.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>

#include <CGAL_bof/Bag_of_features/Fisher_vector_quantizer.h>
#include <CGAL_bof/Bag_of_features/Level_band_quantizers.h>
#include <CGAL_bof/Bag_of_features/Stacked_curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/Vlad_quantizer.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/seconds_since.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE Bof_configuration Bof_configuration::library_default()
{
  Bof_configuration c;
  c.histogram.soft_assignment = true;
  c.histogram.number_of_level_bands = 25;
  c.histogram.normalization = Histogram_normalization::NONE;
  c.size_weight = 0.35;
  c.hks_fusion = 1;
  c.polish_every_candidate = false; // since 2026-12-22: half the encoding time, scores within 0.001 (README, Speed)
  return c;
}

CGAL_BOF_INLINE std::string Bof_configuration::describe() const
{
  std::ostringstream s;
  s << (clustering == Clustering_method::LITERAL_KMEANS ? "literal k-means" : "tangent k-means") << ", K=" << keyshapes
    << ", PCA " << pca_dimension << ", " << restarts << " restarts, DP " << (reparametrization ? "on" : "off")
    << (polish_every_candidate ? "" : " (warp of the best candidate refined)") << "; "
    << (histogram.soft_assignment ? "soft" : "hard") << ", " << histogram.number_of_level_bands << " level band(s), "
    << (histogram.normalization == Histogram_normalization::L1 ? "L1-normalised" : "raw counts") << (tf_idf ? ", tf-idf" : "")
    << ", size weight " << size_weight << ", level weight " << level_weight << "; " << (chi_squared ? "chi2" : "L1")
    << " distance";
  static const char* const encodings[] = {"words",  "VLAD", "Fisher vectors", "words + VLAD", "words + Fisher vectors",
                                          "a level pyramid of words", "words per band of levels",
                                          "pairs of words of neighbouring levels", "words + pairs of neighbouring levels"};
  if(encoding == Curve_encoding::PYRAMID)
    s << "; curves encoded by " << encodings[int(encoding)];
  else if(encoding != Curve_encoding::WORDS)
  {
    s << "; curves encoded by " << encodings[int(encoding)] << " (" << encoding_components << " components, "
      << encoding_level_bands << " band(s)";
    if(encoding == Curve_encoding::WORDS_AND_VLAD || encoding == Curve_encoding::WORDS_AND_FISHER ||
       encoding == Curve_encoding::WORDS_AND_PAIRS)
      s << ", weight " << encoding_weight;
    s << ")";
  }
  if(level_spread > 0) s << "; votes spread over the levels (sigma " << level_spread << " levels)";
  if(hks_fusion > 0) s << "; late fusion with the HKS bag of features (weight " << hks_fusion << ")";
  if(hks_fusion > 0 && hks_time_scale_range > 1) s << ", time scales searched up to " << hks_time_scale_range;
  if(hks_fusion > 0 && hks_partial_tolerance > 0) s << ", partial tolerance " << hks_partial_tolerance;
  return s.str();
}

CGAL_BOF_INLINE Elastic_closed_curve_distance Bof_configuration::embedding_aligner() const
{
  return Elastic_closed_curve_distance(
      parameters::use_reparametrization(reparametrization).polish_every_candidate(polish_every_candidate));
}

CGAL_BOF_INLINE std::string Bof_configuration::apply_overrides(const std::string& overrides)
{
  Bof_configuration c = *this;
  const std::string error = c.apply_overrides_in_place(overrides);
  if(error.empty()) *this = c;
  return error;
}

CGAL_BOF_INLINE std::string Bof_configuration::apply_overrides_in_place(const std::string& overrides)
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
      else if(k == "polish" && (v == "each" || v == "best")) polish_every_candidate = v == "each";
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
      else if(k == "enc" && v == "words") encoding = Curve_encoding::WORDS;
      else if(k == "enc" && v == "vlad") encoding = Curve_encoding::VLAD;
      else if(k == "enc" && v == "fisher") encoding = Curve_encoding::FISHER;
      else if(k == "enc" && v == "words+vlad") encoding = Curve_encoding::WORDS_AND_VLAD;
      else if(k == "enc" && v == "words+fisher") encoding = Curve_encoding::WORDS_AND_FISHER;
      else if(k == "enc" && v == "pyramid") encoding = Curve_encoding::PYRAMID;
      else if(k == "enc" && v == "bandwords") encoding = Curve_encoding::BAND_WORDS;
      else if(k == "enc" && v == "pairs") encoding = Curve_encoding::PAIRS;
      else if(k == "enc" && v == "words+pairs") encoding = Curve_encoding::WORDS_AND_PAIRS;
      else if(k == "lsigma") level_spread = std::stod(v);
      else if(k == "enck") encoding_components = std::stoi(v);
      else if(k == "encbands") encoding_level_bands = std::stoul(v);
      else if(k == "encw") encoding_weight = std::stod(v);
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
  if(encoding_components < 1 || encoding_level_bands < 1) return "enck and encbands must be positive";
  if(!(encoding_weight > 0) || !std::isfinite(encoding_weight)) return "encw must be a positive number";
  if(!(level_spread >= 0) || !std::isfinite(level_spread)) return "lsigma must be a finite number >= 0";
  if(level_spread > 0 && encoding != Curve_encoding::WORDS && encoding != Curve_encoding::WORDS_AND_VLAD &&
     encoding != Curve_encoding::WORDS_AND_FISHER && encoding != Curve_encoding::WORDS_AND_PAIRS)
    return "lsigma spreads the words' votes: it needs enc=words, words+vlad, words+fisher or words+pairs";
  if(!(hks_time_scale_range >= 1) || !std::isfinite(hks_time_scale_range)) return "hscale must be a finite number >= 1";
  if(!(hks_partial_tolerance >= 0 && hks_partial_tolerance <= 1)) return "htol must be in [0, 1]";
  return std::string();
}

namespace internal {

CGAL_BOF_INLINE Curve_quantizer encoding_quantizer(const Bof_configuration& cfg)
{
  const Curve_quantizer vlad(Vlad_quantizer(cfg.encoding_components, cfg.encoding_level_bands));
  const Curve_quantizer fisher(Fisher_vector_quantizer(cfg.encoding_components, cfg.encoding_level_bands));
  const Curve_quantizer pairs(Level_pair_quantizer(cfg.encoding_components, cfg.encoding_level_bands));
  const Curve_quantizer plain_words(Keyshape_quantizer{});
  const Curve_quantizer words = cfg.level_spread > 0 ? Curve_quantizer(Level_spread_quantizer(plain_words, cfg.level_spread)) : plain_words;
  std::vector<std::size_t> resolutions;
  for(std::size_t b : {std::size_t(1), std::size_t(5), cfg.histogram.number_of_level_bands})
    if(b <= cfg.histogram.number_of_level_bands && (resolutions.empty() || resolutions.back() < b)) resolutions.push_back(b);
  switch(cfg.encoding)
  {
  case Curve_encoding::VLAD: return vlad;
  case Curve_encoding::FISHER: return fisher;
  case Curve_encoding::WORDS_AND_VLAD: return Curve_quantizer(Stacked_curve_quantizer().add(words).add(vlad, cfg.encoding_weight));
  case Curve_encoding::WORDS_AND_FISHER: return Curve_quantizer(Stacked_curve_quantizer().add(words).add(fisher, cfg.encoding_weight));
  case Curve_encoding::PYRAMID: return Curve_quantizer(Level_pyramid_quantizer(resolutions));
  case Curve_encoding::PAIRS: return pairs;
  case Curve_encoding::WORDS_AND_PAIRS: return Curve_quantizer(Stacked_curve_quantizer().add(words).add(pairs, cfg.encoding_weight));
  case Curve_encoding::BAND_WORDS:
    return Curve_quantizer(Per_level_band_quantizer(plain_words, cfg.encoding_level_bands, cfg.encoding_components));
  default: return cfg.level_spread > 0 ? words : Curve_quantizer();
  }
}

CGAL_BOF_INLINE Bof_curve_training train_bof_curves(const std::vector<const std::vector<Closed_curve_3>*>& curves,
                                                    const Bof_configuration& cfg, const Bof_distance_matrix_options& o,
                                                    Bof_shared_work& work)
{
  const unsigned seed = o.seed;
  const std::size_t threads = o.number_of_threads;
  std::vector<const Closed_curve_3*> all;
  std::vector<std::size_t> first(curves.size() + 1, 0);
  for(std::size_t m = 0; m < curves.size(); ++m)
  {
    if(curves[m]->empty()) throw Invalid_input("shape " + std::to_string(m), "has no closed curve");
    first[m] = all.size();
    for(const auto& c : *curves[m]) all.push_back(&c);
  }
  first[curves.size()] = all.size();

  if(o.quantizer && (cfg.encoding != Curve_encoding::WORDS || cfg.level_spread > 0))
    throw Invalid_input("bag of closed curves", "a quantiser of one's own replaces the encoding: enc= must stay words, without lsigma");
  const Curve_quantizer quantizer = o.quantizer ? o.quantizer : encoding_quantizer(cfg);
  if(quantizer && cfg.clustering == Clustering_method::ELASTIC_KMEDOIDS)
    throw Invalid_input("bag of closed curves", "a quantiser of one's own works on word-space coordinates, which the elastic "
                                                "k-medoids do not have");
  const auto voc_np = parameters::number_of_keyshapes(quantizer ? 0 : cfg.keyshapes)
                          .pca_dimension(cfg.pca_dimension)
                          .number_of_restarts(cfg.restarts)
                          .clustering_method(cfg.clustering)
                          .size_weight(cfg.size_weight)
                          .level_weight(cfg.level_weight)
                          .random_seed(seed)
                          .number_of_threads(threads);
  Bof_curve_training out;
  Keyshape_vocabulary& voc = out.vocabulary;
  if(cfg.clustering == Clustering_method::TANGENT_KMEANS && o.aligner)
    voc = build_keyshape_vocabulary(all,
                                    compute_curve_tangent_embedding(all, parameters::curve_distance(o.aligner)
                                                                             .random_seed(seed)
                                                                             .number_of_threads(threads)
                                                                             .progress_callback(o.progress)),
                                    voc_np);
  else if(cfg.clustering == Clustering_method::TANGENT_KMEANS)
  {
    auto it = work.embeddings.find(cfg.embedding_key());
    if(it == work.embeddings.end())
    {
      const Elastic_closed_curve_distance distance = cfg.embedding_aligner();
      it = work.embeddings
               .emplace(cfg.embedding_key(),
                        compute_curve_tangent_embedding(all, parameters::curve_distance(distance)
                                                                 .random_seed(seed)
                                                                 .number_of_threads(threads)
                                                                 .progress_callback(o.progress)))
               .first;
    }
    voc = build_keyshape_vocabulary(all, it->second, voc_np);
  }
  else
    voc = build_keyshape_vocabulary(all, voc_np);

  if(quantizer)
  {
    std::vector<int> levels;
    for(const Closed_curve_3* c : all) levels.push_back(c->level);
    std::vector<std::size_t> models(all.size());
    for(std::size_t m = 0; m < curves.size(); ++m) std::fill(models.begin() + std::ptrdiff_t(first[m]), models.begin() + std::ptrdiff_t(first[m + 1]), m);
    Quantizer_training how;
    how.seed = seed;
    how.number_of_threads = threads;
    how.number_of_words = cfg.keyshapes;
    how.number_of_restarts = cfg.restarts;
    how.histogram = cfg.histogram;
    how.models = std::move(models);
    out.quantizer = quantizer.trained(voc.training_features, levels, how);
  }
  std::vector<Eigen::VectorXd>& h = out.histograms;
  h.resize(curves.size());
  internal::parallel_for(curves.size(), threads, [&](std::size_t m) {
    std::vector<int> levels;
    for(std::size_t i = first[m]; i < first[m + 1]; ++i) levels.push_back(all[i]->level);
    const auto rows =
        voc.training_features.middleRows(static_cast<Eigen::Index>(first[m]), static_cast<Eigen::Index>(first[m + 1] - first[m]));
    if(out.quantizer)
    {
      h[m] = out.quantizer.histogram(rows, levels);
      if(static_cast<std::size_t>(h[m].size()) != out.quantizer.dimension() || !h[m].allFinite())
        throw Invalid_input("bag of closed curves", "the quantiser gave shape " + std::to_string(m) + " a histogram of " +
                                                        std::to_string(h[m].size()) + " values, not " +
                                                        std::to_string(out.quantizer.dimension()) + " finite ones");
    }
    else
      h[m] = bag_of_features_from_features(rows, levels, voc, cfg.histogram);
  });
  if(cfg.tf_idf) out.tf_idf_weights = apply_tf_idf(h);
  return out;
}

CGAL_BOF_INLINE Eigen::MatrixXd compute_bof_distance_matrix_with_options(const std::vector<std::vector<Closed_curve_3>>& curves,
                                                                         const std::vector<const Laplace_beltrami_eigenbasis*>& bases,
                                                                         const Bof_configuration& configuration,
                                                                         const Bof_distance_matrix_options& o,
                                                                         Bof_shared_work* shared, Bof_timings* timings)
{
  const unsigned seed = o.seed;
  const std::size_t threads = o.number_of_threads;
  Bof_shared_work local;
  Bof_shared_work& work = shared ? *shared : local;
  Bof_timings t_local;
  Bof_timings& t = timings ? *timings : t_local;
  const Bof_configuration& cfg = configuration;

  std::vector<const std::vector<Closed_curve_3>*> per_shape;
  for(const auto& c : curves) per_shape.push_back(&c);
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Eigen::VectorXd> h = train_bof_curves(per_shape, cfg, o, work).histograms;
  t.vocabulary = internal::seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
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

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_RETRIEVAL_INTERNAL_BAG_OF_CLOSED_CURVES_IMPL_H
