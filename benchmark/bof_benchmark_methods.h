// The per-model stages and the retrieval methods of bof_benchmark (one translation unit: this
// header is included by bof_benchmark.cpp only).
#ifndef CGAL_BOF_BENCHMARK_METHODS_H
#define CGAL_BOF_BENCHMARK_METHODS_H

#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/internal/kmeans.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#define BOF_BENCHMARK_METHOD_LIST "bof, bof-paper, icc, shapedna, hks-bof"

namespace bof_benchmark {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

struct Options
{
  std::string dataset, cla, out = "bof_results";
  std::vector<std::string> methods = {"bof"};
  std::size_t threads = 0;
  std::uint64_t seed = 0;
  bool quiet = false;
  std::size_t eigenpairs = 100;
};

inline std::vector<std::string> split_list(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ','))
  {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if(!item.empty() && std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  return out;
}

// A bag-of-closed-curves configuration: the presets "bof" and "bof-paper", optionally followed by
// ":key=value" overrides (used by the ablation study), e.g. "bof-paper:bands=5:norm=none".
struct Bof_configuration
{
  CGAL_bof::Clustering_method clustering = CGAL_bof::Clustering_method::TANGENT_KMEANS;
  int keyshapes = 32, pca = 30, restarts = 10;
  bool reparametrization = true;
  CGAL_bof::Bag_of_features_options histogram;
  bool tf_idf = false;
  double size_weight = 0, level_weight = 0;
  double hks_fusion = 0; // weight of the HKS bag of features in a late fusion (0: none)
  bool chi2 = false;     // histogram distance: L1 (false) or chi-squared

  std::string describe() const
  {
    std::ostringstream s;
    s << (clustering == CGAL_bof::Clustering_method::LITERAL_KMEANS ? "literal k-means" : "tangent k-means") << ", K=" << keyshapes
      << ", PCA " << pca << ", " << restarts << " restarts, DP " << (reparametrization ? "on" : "off") << "; "
      << (histogram.soft_assignment ? "soft" : "hard") << ", " << histogram.number_of_level_bands << " level band(s), "
      << (histogram.normalization == CGAL_bof::Histogram_normalization::L1 ? "L1-normalised" : "raw counts")
      << (tf_idf ? ", tf-idf" : "") << ", size weight " << size_weight << ", level weight " << level_weight << "; "
      << (chi2 ? "chi2" : "L1") << " distance" << (hks_fusion > 0 ? ", late fusion with HKS-BoF (weight " + std::to_string(hks_fusion) + ")" : "");
    return s.str();
  }
};

inline bool parse_bof_configuration(const std::string& spec, Bof_configuration& c, std::string* error = nullptr)
{
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  std::string item;
  while(std::getline(ss, item, ':')) parts.push_back(item);
  if(parts.empty()) return false;
  c = Bof_configuration();
  if(parts[0] == "bof-paper") {} // the paper as read: hard, L1-normalised keyshape histogram, L1 distance
  else if(parts[0] == "bof")
  {
    // The library's default (issue 10: chosen on shrec10_nonrigid, see the README's ablation).
    c.histogram.number_of_level_bands = 5;
    c.histogram.soft_assignment = true;
    c.histogram.normalization = CGAL_bof::Histogram_normalization::NONE;
  }
  else return false;
  for(std::size_t i = 1; i < parts.size(); ++i)
  {
    const std::size_t eq = parts[i].find('=');
    if(eq == std::string::npos) { if(error) *error = "expected key=value, got '" + parts[i] + "'"; return false; }
    const std::string k = parts[i].substr(0, eq), v = parts[i].substr(eq + 1);
    try
    {
      if(k == "k") c.keyshapes = std::stoi(v);
      else if(k == "pca") c.pca = std::stoi(v);
      else if(k == "restarts") c.restarts = std::stoi(v);
      else if(k == "dp") c.reparametrization = v == "1" || v == "on";
      else if(k == "bands") c.histogram.number_of_level_bands = std::stoul(v);
      else if(k == "soft") c.histogram.soft_assignment = v == "1" || v == "on";
      else if(k == "norm") c.histogram.normalization = v == "none" ? CGAL_bof::Histogram_normalization::NONE : CGAL_bof::Histogram_normalization::L1;
      else if(k == "tfidf") c.tf_idf = v == "1" || v == "on";
      else if(k == "size") c.size_weight = std::stod(v);
      else if(k == "level") c.level_weight = std::stod(v);
      else if(k == "hks") c.hks_fusion = std::stod(v);
      else if(k == "dist") c.chi2 = v == "chi2";
      else if(k == "clustering") c.clustering = v == "literal" ? CGAL_bof::Clustering_method::LITERAL_KMEANS : CGAL_bof::Clustering_method::TANGENT_KMEANS;
      else { if(error) *error = "unknown key '" + k + "'"; return false; }
    }
    catch(const std::exception&)
    {
      if(error) *error = "bad value '" + v + "' for '" + k + "'";
      return false;
    }
  }
  return true;
}

inline bool is_bof_spec(const std::string& m) { return m == "bof" || m == "bof-paper" || m.rfind("bof:", 0) == 0 || m.rfind("bof-paper:", 0) == 0; }

inline bool is_known_method(const std::string& m)
{
  Bof_configuration c;
  return (is_bof_spec(m) && parse_bof_configuration(m, c)) || m == "icc" || m == "shapedna" || m == "hks-bof";
}

inline bool method_needs_curves(const std::string& m) { return is_bof_spec(m) || m == "icc"; }

// Progress on stderr: a counter per stage, rewritten in place on a terminal, a few lines otherwise.
class Progress
{
public:
  Progress(std::string stage, std::size_t total, bool quiet)
    : m_stage(std::move(stage)), m_total(total), m_quiet(quiet), m_tty(isatty(2) != 0),
      m_t0(std::chrono::steady_clock::now())
  {}
  void set(std::size_t done, std::size_t total)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_total = total;
    m_done = done;
    print(false);
  }
  void tick()
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_done;
    print(false);
  }
  void finish()
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    print(true);
  }

private:
  void print(bool final_line)
  {
    if(m_quiet || m_total == 0) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_t0).count();
    const std::size_t decile = 10 * m_done / m_total;
    if(!m_tty && !final_line && decile == m_last_decile) return;
    m_last_decile = decile;
    if(final_line && m_printed_final) return;
    std::ostringstream line;
    line << "[" << m_stage << "] " << m_done << "/" << m_total << "  " << std::fixed << std::setprecision(1) << s << " s";
    if(m_tty) std::cerr << "\r" << line.str() << (final_line ? "\n" : "") << std::flush;
    else if(final_line || m_done < m_total) std::cerr << line.str() << "\n";
    if(final_line) m_printed_final = true;
  }
  std::string m_stage;
  std::size_t m_total, m_done = 0, m_last_decile = 0;
  bool m_quiet, m_tty, m_printed_final = false;
  std::chrono::steady_clock::time_point m_t0;
  std::mutex m_mutex;
};

struct Model_data
{
  std::string name, mesh_file;
  std::size_t class_index = 0;
  bool ok = false;
  std::string error;
  CGAL_bof::Mesh_preparation_report preparation;
  CGAL_bof::Laplace_beltrami_eigenbasis basis;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::Level_curve_statistics curve_statistics;
  std::size_t feature_points = 0;
};

struct Collection
{
  std::vector<Model_data> models;
  bool with_curves = false;

  std::vector<std::size_t> good_models() const
  {
    std::vector<std::size_t> ok;
    for(std::size_t i = 0; i < models.size(); ++i)
      if(models[i].ok) ok.push_back(i);
    return ok;
  }

  std::string curve_statistics_json() const
  {
    std::vector<std::size_t> n, fp;
    std::size_t open = 0, tiny = 0, empty = 0;
    for(const Model_data& m : models)
      if(m.ok && with_curves)
      {
        n.push_back(m.curves.size());
        fp.push_back(m.feature_points);
        open += m.curve_statistics.open_loops_dropped;
        tiny += m.curve_statistics.tiny_loops_dropped;
        empty += m.curve_statistics.empty_levels;
      }
    if(n.empty()) return "null";
    std::sort(n.begin(), n.end());
    std::sort(fp.begin(), fp.end());
    std::ostringstream s;
    s << "{\"min\": " << n.front() << ", \"median\": " << n[n.size() / 2] << ", \"max\": " << n.back()
      << ", \"feature_points_min\": " << fp.front() << ", \"feature_points_median\": " << fp[fp.size() / 2]
      << ", \"feature_points_max\": " << fp.back() << ", \"open_loops_dropped\": " << open
      << ", \"tiny_loops_dropped\": " << tiny << ", \"empty_levels\": " << empty << "}";
    return s.str();
  }
};

struct Stage_seconds
{
  double preparation = 0, eigenbasis = 0, curves = 0;
};

inline double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// Stages 0-4 for every model, one model per thread; a model that fails is kept with its error.
inline Collection describe_models(const CGAL_bof::Dataset& dataset, const Options& opt, Stage_seconds& seconds)
{
  namespace bp = CGAL_bof::parameters;
  Collection col;
  col.models.resize(dataset.number_of_models());
  for(const std::string& m : opt.methods) col.with_curves = col.with_curves || method_needs_curves(m);
  std::vector<Mesh> meshes(dataset.number_of_models());
  std::vector<double> prep_seconds(meshes.size(), 0), eigen_seconds(meshes.size(), 0);
  {
    Progress progress("eigenbasis", meshes.size(), opt.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    CGAL_bof::internal::parallel_for(meshes.size(), opt.threads, [&](std::size_t i) {
      Model_data& m = col.models[i];
      m.name = dataset.models[i].name;
      m.mesh_file = dataset.models[i].mesh_file;
      m.class_index = dataset.models[i].class_index;
      try
      {
        const auto a = std::chrono::steady_clock::now();
        m.preparation = CGAL_bof::read_triangle_mesh(m.mesh_file, meshes[i]);
        const auto b = std::chrono::steady_clock::now();
        m.basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(meshes[i], bp::number_of_eigenpairs(opt.eigenpairs));
        const auto c = std::chrono::steady_clock::now();
        prep_seconds[i] = seconds_between(a, b);
        eigen_seconds[i] = seconds_between(b, c);
        m.ok = true;
      }
      catch(const CGAL_bof::Invalid_input& e)
      {
        m.error = e.reason();
      }
      catch(const std::exception& e)
      {
        m.error = e.what();
      }
      progress.tick();
    });
    progress.finish();
    const double wall = seconds_between(t0, std::chrono::steady_clock::now());
    // Split the wall time of the pass between the two stages in proportion of their thread time.
    double p = 0, e = 0;
    for(std::size_t i = 0; i < meshes.size(); ++i) { p += prep_seconds[i]; e += eigen_seconds[i]; }
    seconds.preparation = p + e > 0 ? wall * p / (p + e) : 0;
    seconds.eigenbasis = wall - seconds.preparation;
  }
  if(col.with_curves)
  {
    Progress progress("curves", meshes.size(), opt.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    CGAL_bof::internal::parallel_for(meshes.size(), opt.threads, [&](std::size_t i) {
      Model_data& m = col.models[i];
      if(!m.ok) { progress.tick(); return; }
      try
      {
        std::vector<Mesh::Vertex_index> fp;
        CGAL_bof::extract_shape_curves(meshes[i], m.basis, std::back_inserter(m.curves),
                                       bp::feature_points_output(std::back_inserter(fp)).curve_statistics(&m.curve_statistics));
        m.feature_points = fp.size();
        if(m.curves.empty())
        {
          m.ok = false;
          m.error = "no closed curve could be extracted (" + std::to_string(m.curve_statistics.open_loops_dropped) +
                    " open and " + std::to_string(m.curve_statistics.tiny_loops_dropped) + " tiny loops dropped)";
        }
      }
      catch(const CGAL_bof::Invalid_input& e)
      {
        m.ok = false;
        m.error = e.reason();
      }
      catch(const std::exception& e)
      {
        m.ok = false;
        m.error = e.what();
      }
      progress.tick();
    });
    progress.finish();
    seconds.curves = seconds_between(t0, std::chrono::steady_clock::now());
  }
  return col;
}

struct Method_seconds
{
  double descriptors = 0, vocabulary = 0, matching = 0;
};

struct Method_output
{
  Eigen::MatrixXd distances;
  Method_seconds seconds;
  std::string notes;
};

inline Method_output run_shapedna(const Collection& col, const std::vector<std::size_t>& ok, const Options& opt)
{
  Method_output out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> d;
  for(std::size_t i : ok) d.push_back(CGAL_bof::compute_shapedna(col.models[i].basis));
  const auto t1 = std::chrono::steady_clock::now();
  out.distances = CGAL_bof::compute_distance_matrix(
      d, CGAL_bof::parameters::histogram_distance(CGAL_bof::Shapedna_distance()).number_of_threads(opt.threads));
  out.seconds.descriptors = seconds_between(t0, t1);
  out.seconds.matching = seconds_between(t1, std::chrono::steady_clock::now());
  out.notes = "first 50 non-zero eigenvalues of the unit-area mesh, divided by their index; Euclidean distance";
  return out;
}

inline Method_output run_hks_bof(const Collection& col, const std::vector<std::size_t>& ok, const Options& opt)
{
  namespace bp = CGAL_bof::parameters;
  Method_output out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bases;
  for(std::size_t i : ok) bases.push_back(&col.models[i].basis);
  const CGAL_bof::Hks_vocabulary voc = CGAL_bof::build_hks_vocabulary(
      bases, bp::random_seed(static_cast<unsigned>(opt.seed)).number_of_threads(opt.threads));
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> h(bases.size());
  CGAL_bof::internal::parallel_for(bases.size(), opt.threads, [&](std::size_t i) { h[i] = voc.histogram(*bases[i]); });
  const auto t2 = std::chrono::steady_clock::now();
  out.distances = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(CGAL_bof::L1_histogram_distance()).number_of_threads(opt.threads));
  out.seconds.vocabulary = seconds_between(t0, t1);
  out.seconds.descriptors = seconds_between(t1, t2);
  out.seconds.matching = seconds_between(t2, std::chrono::steady_clock::now());
  out.notes = "HKS at 16 log-spaced times, 64 words, soft assignment, L1";
  return out;
}

// What several methods of one run share: the tangent embeddings of the curves (one per alignment
// setting) and the HKS bag-of-features distances (for the late fusion).
struct Shared_results
{
  std::map<bool, CGAL_bof::Curve_tangent_embedding> embeddings; // key: DP reparametrisation on/off
  std::map<bool, double> embedding_seconds;
  Eigen::MatrixXd hks_distances;
  double hks_seconds = 0;
};

inline double median_off_diagonal(const Eigen::MatrixXd& D)
{
  std::vector<double> v;
  for(Eigen::Index i = 0; i < D.rows(); ++i)
    for(Eigen::Index j = i + 1; j < D.cols(); ++j) v.push_back(D(i, j));
  if(v.empty()) return 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2] > 0 ? v[v.size() / 2] : 1;
}

inline Method_output run_bof(const std::string& spec, const Collection& col, const std::vector<std::size_t>& ok,
                             const Options& opt, Shared_results& shared)
{
  namespace bp = CGAL_bof::parameters;
  Bof_configuration cfg;
  std::string error;
  if(!parse_bof_configuration(spec, cfg, &error)) throw std::runtime_error("bad method '" + spec + "': " + error);
  Method_output out;
  out.notes = cfg.describe();
  std::vector<const CGAL_bof::Closed_curve_3*> curves;
  std::vector<std::size_t> first(ok.size() + 1, 0);
  for(std::size_t m = 0; m < ok.size(); ++m)
  {
    first[m] = curves.size();
    for(const auto& c : col.models[ok[m]].curves) curves.push_back(&c);
  }
  first[ok.size()] = curves.size();

  const auto t0 = std::chrono::steady_clock::now();
  CGAL_bof::Keyshape_vocabulary voc;
  const auto voc_np = bp::number_of_keyshapes(cfg.keyshapes).pca_dimension(cfg.pca).number_of_restarts(cfg.restarts)
                          .clustering_method(cfg.clustering).size_weight(cfg.size_weight).level_weight(cfg.level_weight)
                          .random_seed(static_cast<unsigned>(opt.seed)).number_of_threads(opt.threads);
  double embedding_seconds = 0;
  if(cfg.clustering == CGAL_bof::Clustering_method::TANGENT_KMEANS)
  {
    auto it = shared.embeddings.find(cfg.reparametrization);
    if(it == shared.embeddings.end())
    {
      Progress progress(std::string("alignment to the mean shape") + (cfg.reparametrization ? "" : " (no DP)"), curves.size(), opt.quiet);
      const auto a = std::chrono::steady_clock::now();
      CGAL_bof::Elastic_closed_curve_distance distance(bp::use_reparametrization(cfg.reparametrization));
      auto e = CGAL_bof::compute_curve_tangent_embedding(
          curves, bp::curve_distance(distance).random_seed(static_cast<unsigned>(opt.seed)).number_of_threads(opt.threads)
                      .progress_callback(std::function<void(std::size_t, std::size_t)>(
                          [&progress](std::size_t d, std::size_t t) { progress.set(d, t); })));
      progress.finish();
      embedding_seconds = seconds_between(a, std::chrono::steady_clock::now());
      shared.embedding_seconds[cfg.reparametrization] = embedding_seconds;
      it = shared.embeddings.emplace(cfg.reparametrization, std::move(e)).first;
    }
    else
      out.notes += " (tangent embedding shared with an earlier method of this run)";
    voc = CGAL_bof::build_keyshape_vocabulary(curves, it->second, voc_np);
  }
  else
    voc = CGAL_bof::build_keyshape_vocabulary(curves, voc_np);
  const auto t1 = std::chrono::steady_clock::now();

  std::vector<Eigen::VectorXd> h(ok.size());
  for(std::size_t m = 0; m < ok.size(); ++m)
  {
    const Eigen::Index n = static_cast<Eigen::Index>(first[m + 1] - first[m]);
    std::vector<int> levels;
    for(std::size_t i = first[m]; i < first[m + 1]; ++i) levels.push_back(curves[i]->level);
    h[m] = CGAL_bof::bag_of_features_from_features(voc.training_features.middleRows(static_cast<Eigen::Index>(first[m]), n),
                                                   levels, voc, cfg.histogram);
  }
  if(cfg.tf_idf) CGAL_bof::apply_tf_idf(h);
  const auto t2 = std::chrono::steady_clock::now();
  if(cfg.chi2)
    out.distances = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(CGAL_bof::Chi_squared_histogram_distance()).number_of_threads(opt.threads));
  else
    out.distances = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(CGAL_bof::L1_histogram_distance()).number_of_threads(opt.threads));
  if(cfg.hks_fusion > 0)
  {
    if(shared.hks_distances.size() == 0)
    {
      const Method_output hks = run_hks_bof(col, ok, opt);
      shared.hks_distances = hks.distances;
      shared.hks_seconds = hks.seconds.vocabulary + hks.seconds.descriptors + hks.seconds.matching;
      out.seconds.descriptors += shared.hks_seconds;
    }
    out.distances = out.distances / median_off_diagonal(out.distances) +
                    cfg.hks_fusion * shared.hks_distances / median_off_diagonal(shared.hks_distances);
  }
  out.seconds.vocabulary = seconds_between(t0, t1);
  out.seconds.descriptors += seconds_between(t1, t2);
  out.seconds.matching = seconds_between(t2, std::chrono::steady_clock::now());
  return out;
}

inline Method_output run_method(const std::string& name, const Collection& col, const std::vector<std::size_t>& ok,
                                const Options& opt, Shared_results& shared)
{
  if(name == "shapedna") return run_shapedna(col, ok, opt);
  if(name == "hks-bof")
  {
    Method_output o = run_hks_bof(col, ok, opt);
    if(shared.hks_distances.size() == 0) shared.hks_distances = o.distances;
    return o;
  }
  if(is_bof_spec(name)) return run_bof(name, col, ok, opt, shared);
  throw std::runtime_error("method '" + name + "' is not available in this build yet");
}

} // namespace bof_benchmark

#endif // CGAL_BOF_BENCHMARK_METHODS_H
