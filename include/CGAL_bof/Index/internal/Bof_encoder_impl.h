// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Bof_encoder (Index/Bof_encoder.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_BOF_ENCODER_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_BOF_ENCODER_IMPL_H

#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/internal/hks_vocabulary_io.h>
#include <CGAL_bof/Index/internal/matrix_io.h>

#include <cstdint>
#include <sstream>

namespace CGAL_bof {
namespace internal {

// The number of extra word coordinates (size, level) of a vocabulary.
inline Eigen::Index extra_coordinates(const Keyshape_vocabulary& v) { return (v.size_weight != 0 ? 1 : 0) + (v.level_weight != 0 ? 1 : 0); }

// The length 3T of the raw vector of a curve (tangent vector or flattened samples) that the
// vocabulary projects: from the mean shape, else the PCA axes, else the word centres.
inline Eigen::Index raw_dimension(const Keyshape_vocabulary& v)
{
  if(v.method == Clustering_method::TANGENT_KMEANS) return 3 * v.embedding.mean.cols();
  return v.pca_axes.size() ? v.pca_axes.rows() : v.centers.cols() - extra_coordinates(v);
}

} // namespace internal

CGAL_BOF_INLINE Bof_configuration Bof_encoder::configuration(const std::string& specification)
{
  const std::size_t colon = specification.find(':');
  const std::string preset = specification.substr(0, colon);
  Bof_configuration cfg;
  if(preset == "bof") cfg = Bof_configuration::library_default();
  else if(preset == "bof-paper") cfg = Bof_configuration::paper();
  else throw Invalid_input(specification, "not a bag of closed curves (bof or bof-paper, with :key=value options)");
  if(colon != std::string::npos)
  {
    const std::string e = cfg.apply_overrides(specification.substr(colon + 1));
    if(!e.empty()) throw Invalid_input(specification, e);
  }
  if(cfg.chi_squared)
    throw Invalid_input(specification, "dist=chi2 is not a vector metric; an index needs L1 (use bof_benchmark for chi2)");
  if(cfg.hks_fusion > 0 && (cfg.hks_time_scale_range != 1 || cfg.hks_partial_tolerance != 0))
    throw Invalid_input(specification, "the HKS scale search (hscale > 1 or htol > 0) is a pairwise distance, not a vector "
                                       "metric; an index needs hscale=1 and htol=0 (use bof_benchmark for the search)");
  if(cfg.clustering == Clustering_method::ELASTIC_KMEDOIDS)
    throw Invalid_input(specification, "an elastic k-medoids vocabulary has no vector form");
  return cfg;
}

CGAL_BOF_INLINE std::shared_ptr<const Bof_encoder> Bof_encoder::train(const std::vector<const Shape_description*>& training,
                                                                       const std::string& specification,
                                                                       const Training_options& options,
                                                                       Bof_shared_work* shared,
                                                                       const Bof_stages& stages)
{
  auto e = std::make_shared<Bof_encoder>();
  e->m_configuration = configuration(specification);
  e->m_library_specification = specification;
  e->name(stages);
  const Bof_configuration& cfg = e->m_configuration;
  if(training.empty()) throw Invalid_input(specification, "training needs at least one model");

  std::vector<const std::vector<Closed_curve_3>*> curves;
  for(const Shape_description* d : training)
  {
    if(d->curves.empty()) throw Invalid_input(d->name, "has no closed curve (" + specification + " cannot describe it)");
    curves.push_back(&d->curves);
  }
  internal::Bof_distance_matrix_options o;
  o.seed = options.seed;
  o.number_of_threads = options.number_of_threads;
  o.progress = options.progress;
  o.aligner = stages.aligner;
  o.quantizer = stages.quantizer;
  Bof_shared_work own;
  internal::Bof_curve_training t = internal::train_bof_curves(curves, cfg, o, shared && !stages.aligner ? *shared : own);
  e->m_vocabulary = std::move(t.vocabulary);
  e->m_quantizer = std::move(t.quantizer);
  if(e->m_quantizer && internal::raw_dimension(e->m_vocabulary) < 3)
    throw Invalid_input(specification, "a quantiser other than the words (enc=, or one's own) needs the tangent embedding or a "
                                       "PCA (pca > 0): without either the index could not check the number of samples of a curve");
  e->m_tf_idf = std::move(t.tf_idf_weights);
  // What the vocabulary keeps only for training: not needed to encode.
  e->m_vocabulary.training_features = internal::Row_matrix();
  e->m_vocabulary.training_words.clear();
  e->m_vocabulary.embedding.vectors = internal::Row_matrix();
  e->m_vocabulary.embedding.distances_to_mean.clear();

  std::vector<Eigen::VectorXd> g;
  if(cfg.hks_fusion > 0)
  {
    std::vector<const Laplace_beltrami_eigenbasis*> bases;
    for(const Shape_description* d : training) bases.push_back(&d->spectral());
    e->m_hks = build_hks_vocabulary(bases, parameters::random_seed(options.seed).number_of_threads(options.number_of_threads));
    g.resize(bases.size());
    internal::parallel_for(bases.size(), options.number_of_threads, [&](std::size_t i) { g[i] = e->m_hks.histogram(*bases[i]); });
    const std::size_t threads = options.number_of_threads;
    const double mc = internal::median_off_diagonal(
        compute_distance_matrix(t.histograms, parameters::histogram_distance(L1_histogram_distance()).number_of_threads(threads)));
    const double mh = internal::median_off_diagonal(
        compute_distance_matrix(g, parameters::histogram_distance(L1_histogram_distance()).number_of_threads(threads)));
    e->m_curve_scale = 1 / mc;
    e->m_hks_scale = cfg.hks_fusion / mh;
  }
  e->m_training_vectors.resize(training.size());
  for(std::size_t i = 0; i < training.size(); ++i)
  {
    // t.histograms are the batch method's histograms, tf-idf applied
    std::vector<float>& x = e->m_training_vectors[i];
    const Eigen::VectorXd& h = t.histograms[i];
    x.resize(e->dimension());
    for(Eigen::Index k = 0; k < h.size(); ++k) x[std::size_t(k)] = float(h[k] * e->m_curve_scale);
    if(cfg.hks_fusion > 0)
      for(Eigen::Index k = 0; k < g[i].size(); ++k) x[std::size_t(h.size() + k)] = float(g[i][k] * e->m_hks_scale);
  }
  return e;
}

CGAL_BOF_INLINE std::vector<float> Bof_encoder::assemble(const Eigen::VectorXd& histogram, const Laplace_beltrami_eigenbasis* basis) const
{
  std::vector<float> x(dimension());
  for(Eigen::Index k = 0; k < histogram.size(); ++k)
    x[std::size_t(k)] = float((m_tf_idf.size() ? histogram[k] * m_tf_idf[k] : histogram[k]) * m_curve_scale);
  if(fused())
  {
    const Eigen::VectorXd g = m_hks.histogram(*basis);
    for(Eigen::Index k = 0; k < g.size(); ++k) x[std::size_t(histogram.size() + k)] = float(g[k] * m_hks_scale);
  }
  return x;
}

CGAL_BOF_INLINE std::vector<float> Bof_encoder::encode(const Shape_description& d) const
{
  if(d.curves.empty()) throw Invalid_input(d.name, "has no closed curve (" + m_specification + " cannot describe it)");
  if(fused() && d.spectral().number_of_vertices() == 0) throw Invalid_input(d.name, "has no eigenbasis (the HKS half needs it)");
  const Eigen::Index T = internal::raw_dimension(m_vocabulary) / 3;
  for(const Closed_curve_3& c : d.curves)
    if(Eigen::Index(c.size()) != T)
      throw Invalid_input(d.name, "has curves of " + std::to_string(c.size()) + " samples; the index was trained on " +
                                      std::to_string(T) + " (describe it with the same number of samples)");
  const internal::Row_matrix features = m_vocabulary.features(d.curves, 0);
  std::vector<int> levels;
  for(const Closed_curve_3& c : d.curves) levels.push_back(c.level);
  if(!m_quantizer)
    return assemble(bag_of_features_from_features(features, levels, m_vocabulary, m_configuration.histogram), &d.spectral());
  const Eigen::VectorXd h = m_quantizer.histogram(features, levels);
  if(static_cast<std::size_t>(h.size()) != curve_dimension() || !h.allFinite())
    throw Invalid_input(d.name, "the quantiser of " + m_method + " gave a histogram of " + std::to_string(h.size()) + " values, not " +
                                    std::to_string(curve_dimension()) + " finite ones");
  return assemble(h, &d.spectral());
}

CGAL_BOF_INLINE void Bof_encoder::write(internal::Byte_writer& w) const
{
  const Keyshape_vocabulary& v = m_vocabulary;
  w.put_string(m_library_specification);
  w.put(std::uint32_t(v.method));
  internal::put_matrix(w, v.embedding.mean);
  internal::put_matrix(w, v.pca_mean);
  internal::put_matrix(w, v.pca_axes);
  for(double x : {v.size_weight, v.level_weight, v.size_mean, v.size_std, v.level_mean, v.level_std, v.shape_spread,
                  v.soft_bandwidth, v.dispersion})
    w.put(x);
  internal::put_matrix(w, v.centers);
  internal::put_matrix(w, m_tf_idf);
  w.put(m_curve_scale);
  w.put(m_hks_scale);
  internal::put_hks_vocabulary(w, m_hks);
  if(m_quantizer)
  {
    // A method of one's own (its read function passes the quantiser to read()) or enc= other
    // than words (read() makes the quantiser from the configuration).
    std::ostringstream q(std::ios::binary);
    m_quantizer.write(q);
    w.put_string(q.str());
  }
  // Last, so that a state written before it existed ends here: the warp refinement of the
  // alignment to the mean shape (1: every seed candidate, the only alignment before 2026-12-22).
  w.put(std::uint8_t(m_configuration.polish_every_candidate ? 1 : 0));
}

CGAL_BOF_INLINE void Bof_encoder::name(const Bof_stages& stages)
{
  // A replaced stage under the library's name would be read back with the library's stages.
  if((stages.aligner || stages.quantizer) && (stages.method.empty() || stages.method == "bof" || stages.method == "bof-paper"))
    throw Invalid_input(m_library_specification, std::string("a method with a ") + (stages.aligner ? "curve aligner" : "quantiser") +
                                                     " of its own needs a name of its own (Bof_stages::method), not bof or "
                                                     "bof-paper: an index would read it back with the library's stages");
  if(stages.method.find(':') != std::string::npos)
    throw Invalid_input(stages.method, "a method name must contain no ':'");
  const std::size_t colon = m_library_specification.find(':');
  m_method = stages.method.empty() ? m_library_specification.substr(0, colon) : stages.method;
  m_specification = colon == std::string::npos ? m_method : m_method + m_library_specification.substr(colon);
}

CGAL_BOF_INLINE std::shared_ptr<const Bof_encoder> Bof_encoder::read(internal::Byte_reader& r, std::string& why,
                                                                      const Bof_stages& stages)
{
  auto e = std::make_shared<Bof_encoder>();
  std::string spec;
  if(!r.get_string(spec)) return (why = "truncated specification"), nullptr;
  try
  {
    e->m_configuration = configuration(spec);
  }
  catch(const Invalid_input& x)
  {
    return (why = std::string("bad specification: ") + x.what()), nullptr;
  }
  e->m_library_specification = spec;
  try
  {
    e->name(stages);
  }
  catch(const Invalid_input& x)
  {
    return (why = x.what()), nullptr;
  }
  Keyshape_vocabulary& v = e->m_vocabulary;
  std::uint32_t method = 0;
  if(!r.get(method) || method > std::uint32_t(Clustering_method::LITERAL_KMEANS) ||
     method == std::uint32_t(Clustering_method::ELASTIC_KMEDOIDS))
    return (why = "bad clustering method"), nullptr;
  v.method = Clustering_method(method);
  v.embedding.aligner = stages.aligner;
  if(!internal::get_matrix(r, v.embedding.mean, "mean shape", why) || !internal::get_matrix(r, v.pca_mean, "PCA mean", why) ||
     !internal::get_matrix(r, v.pca_axes, "PCA axes", why))
    return nullptr;
  double* scalars[] = {&v.size_weight, &v.level_weight, &v.size_mean, &v.size_std, &v.level_mean, &v.level_std,
                       &v.shape_spread, &v.soft_bandwidth, &v.dispersion};
  for(double* x : scalars)
    if(!internal::get_finite(r, *x, "vocabulary constants", why)) return nullptr;
  if(!internal::get_matrix(r, v.centers, "keyshape centres", why) || !internal::get_matrix(r, e->m_tf_idf, "tf-idf weights", why) ||
     !internal::get_finite(r, e->m_curve_scale, "curve scale", why) || !internal::get_finite(r, e->m_hks_scale, "HKS scale", why))
    return nullptr;
  if(!internal::get_hks_vocabulary(r, e->m_hks, !e->fused(), why)) return nullptr;
  // The prototype the state is read into: the method's own, or that of the configuration's enc=.
  const Curve_quantizer prototype = stages.quantizer ? stages.quantizer : internal::encoding_quantizer(e->m_configuration);
  if(prototype)
  {
    std::string state;
    if(!r.get_string(state)) return (why = "truncated quantiser state"), nullptr;
    try
    {
      std::istringstream q(state, std::ios::binary);
      e->m_quantizer = prototype.read(q);
    }
    catch(const std::exception& x)
    {
      return (why = std::string("bad quantiser state: ") + x.what()), nullptr;
    }
  }

  // The alignment the model was trained with: recorded last; absent from states written before
  // the choice existed, which all refined every candidate.
  std::uint8_t polish_every = 1;
  if(r.remaining() > 0 && (!r.get(polish_every) || polish_every > 1)) return (why = "bad alignment flag"), nullptr;
  e->m_configuration.polish_every_candidate = polish_every == 1;
  v.embedding.distance = e->m_configuration.embedding_aligner();

  // Consistency of the sizes (a damaged file that passed its checksum would be a bug, a file
  // written by other code a mistake: both end here rather than in an out-of-bounds read).
  const Bof_configuration& cfg = e->m_configuration;
  const Eigen::Index extra = internal::extra_coordinates(v), raw = internal::raw_dimension(v);
  const Eigen::Index shape_dim = v.pca_axes.size() ? v.pca_axes.cols() : raw;
  const bool words = !e->m_quantizer; // a quantiser holds its own words
  if(raw < 3 || raw % 3 != 0 || (v.pca_axes.size() && (v.pca_axes.rows() != raw || v.pca_mean.size() != raw)) ||
     (words && (v.centers.rows() < 1 || v.centers.cols() != shape_dim + extra)) || (!words && v.centers.size() != 0))
    return (why = "the vocabulary's dimensions do not agree"), nullptr;
  if((words && !(v.soft_bandwidth > 0)) || !(v.size_std > 0) || !(v.level_std > 0) || !(e->m_curve_scale > 0) || !(e->m_hks_scale >= 0))
    return (why = "a scale of the vocabulary is not positive"), nullptr;
  if(e->m_tf_idf.size() != 0 && std::size_t(e->m_tf_idf.size()) != e->curve_dimension())
    return (why = "the tf-idf weights do not match the histogram size"), nullptr;
  return e;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_BOF_ENCODER_IMPL_H
