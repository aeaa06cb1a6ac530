// The per-model stages and the retrieval methods of bof_benchmark (one translation unit: this
// header is included by bof_benchmark.cpp only).
#ifndef CGAL_BOF_BENCHMARK_METHODS_H
#define CGAL_BOF_BENCHMARK_METHODS_H

#include "bof_benchmark_cache.h"

#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Baselines/icc_distance.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Preparation/fill_holes.h>
#include <CGAL_bof/Preparation/simplify_triangle_mesh.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/internal/kmeans.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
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
  std::vector<double> partial_fractions; // --partial
  std::string partial_mode = "ball";    // --partial-mode
  bool fill_holes = false;               // --fill-holes
  bool combined = false;                 // --combined
  std::size_t held_out = 0;              // --held-out K (0: none)
  bool resume = false;                   // --resume
  bool use_cache = true;                 // --no-cache turns it off
  std::string cache;                     // --cache (default: OUT/cache)
  std::size_t simulate_interrupt = 0;    // --simulate-interrupt (tests)
  std::size_t target_vertices = 0;       // --target-vertices (0: meshes as read)
};

// Stage 0 of a model: read and prepare the file, then simplify it when --target-vertices asks.
inline CGAL_bof::Mesh_preparation_report read_model_mesh(const Options& opt, const std::string& file, Mesh& mesh)
{
  CGAL_bof::Mesh_preparation_report report = CGAL_bof::read_triangle_mesh(file, mesh);
  CGAL_bof::simplify_triangle_mesh(mesh, opt.target_vertices, &report);
  return report;
}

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

// A bag-of-closed-curves method: the presets "bof" and "bof-paper", optionally followed by
// ":key=value" overrides (used by the ablation study), e.g. "bof-paper:bands=5:norm=none".
inline bool parse_bof_configuration(const std::string& spec, CGAL_bof::Bof_configuration& c, std::string* error = nullptr)
{
  const std::size_t colon = spec.find(':');
  const std::string preset = spec.substr(0, colon);
  if(preset == "bof-paper") c = CGAL_bof::Bof_configuration::paper();
  else if(preset == "bof") c = CGAL_bof::Bof_configuration::library_default();
  else return false;
  if(colon == std::string::npos) return true;
  const std::string problem = c.apply_overrides(spec.substr(colon + 1));
  if(error) *error = problem;
  return problem.empty();
}

inline bool is_bof_spec(const std::string& m) { return m == "bof" || m == "bof-paper" || m.rfind("bof:", 0) == 0 || m.rfind("bof-paper:", 0) == 0; }

// The ICC baseline: "icc" (nearest-curve matching, penalty pi/2, tangent approximation of the
// curve distances), optionally followed by ":key=value" overrides: matching=nearest|optimal,
// penalty=<radians>, mode=tangent|exact (exact: the elastic distance for every curve pair; about
// 6 min on 25 models, hours on 200), e.g. "icc:matching=optimal:penalty=1".
struct Icc_options
{
  CGAL_bof::Icc_curve_matching matching = CGAL_bof::Icc_curve_matching::NEAREST;
  double penalty = CGAL_bof::Icc_distance<>::default_empty_level_penalty();
  CGAL_bof::Icc_distance_mode mode = CGAL_bof::Icc_distance_mode::TANGENT_APPROXIMATION;

  std::string describe() const
  {
    std::ostringstream s;
    s << "per-level " << (matching == CGAL_bof::Icc_curve_matching::NEAREST ? "symmetric nearest-curve matching" : "optimal assignment")
      << " of the curves, penalty " << penalty << " for a level that only one model has, mean over levels; "
      << (mode == CGAL_bof::Icc_distance_mode::EXACT ? "exact elastic curve distances"
                                                     : "curve distances approximated in the tangent space at the global mean shape");
    return s.str();
  }
};

inline bool is_icc_spec(const std::string& m) { return m == "icc" || m.rfind("icc:", 0) == 0; }

inline bool parse_icc_options(const std::string& spec, Icc_options& o, std::string* error = nullptr)
{
  auto fail = [&](const std::string& why) {
    if(error) *error = why;
    return false;
  };
  if(!is_icc_spec(spec)) return fail("not an icc method");
  o = Icc_options();
  std::stringstream ss(spec.size() > 3 ? spec.substr(4) : std::string());
  std::string item;
  while(std::getline(ss, item, ':'))
  {
    if(item.empty()) continue;
    const std::size_t eq = item.find('=');
    if(eq == std::string::npos) return fail("expected key=value, got '" + item + "'");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    if(k == "matching" && (v == "nearest" || v == "optimal"))
      o.matching = v == "optimal" ? CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT : CGAL_bof::Icc_curve_matching::NEAREST;
    else if(k == "mode" && (v == "tangent" || v == "exact"))
      o.mode = v == "exact" ? CGAL_bof::Icc_distance_mode::EXACT : CGAL_bof::Icc_distance_mode::TANGENT_APPROXIMATION;
    else if(k == "penalty")
    {
      try
      {
        std::size_t used = 0;
        o.penalty = std::stod(v, &used);
        if(used != v.size() || !std::isfinite(o.penalty) || o.penalty < 0) return fail("bad penalty '" + v + "'");
      }
      catch(const std::exception&)
      {
        return fail("bad penalty '" + v + "'");
      }
    }
    else
      return fail("unknown key or value '" + item + "'");
  }
  return true;
}

// hks-bof[:hscale=R][:htol=G]: the HKS bag of features, with the time-scale search up to R
// (default 1: none) and the partial tolerance G (default 0), see compute_hks_distance_matrix().
inline bool is_hks_spec(const std::string& m) { return m == "hks-bof" || m.rfind("hks-bof:", 0) == 0; }

struct Hks_options
{
  double range = 1, tolerance = 0;
  std::pair<double, double> key() const { return {range, tolerance}; }
};

inline bool parse_hks_options(const std::string& spec, Hks_options& o, std::string* error = nullptr)
{
  o = Hks_options();
  std::string e;
  if(!is_hks_spec(spec)) e = "not an hks-bof method";
  std::stringstream ss(spec.size() > 8 ? spec.substr(8) : std::string());
  std::string item;
  while(e.empty() && std::getline(ss, item, ':'))
  {
    const std::size_t eq = item.find('=');
    const std::string k = item.substr(0, eq), v = eq == std::string::npos ? std::string() : item.substr(eq + 1);
    double x = 0;
    try
    {
      std::size_t used = 0;
      x = std::stod(v, &used);
      if(used != v.size()) throw std::invalid_argument("trailing characters");
    }
    catch(const std::exception&)
    {
      e = "bad value in '" + item + "' (hks-bof takes hscale=R, htol=G)";
      break;
    }
    if(k == "hscale" && x >= 1 && std::isfinite(x)) o.range = x;
    else if(k == "htol" && x >= 0 && x <= 1) o.tolerance = x;
    else e = "unknown key or value '" + item + "' (hks-bof takes hscale=R >= 1, htol=G in [0, 1])";
  }
  if(error) *error = e;
  return e.empty();
}

// "" for a method this build runs; otherwise the usage error: an unknown method, or a known one
// with a bad option (and what is wrong with it).
inline std::string method_error(const std::string& m)
{
  std::string e;
  bool ok = false;
  if(is_bof_spec(m))
  {
    CGAL_bof::Bof_configuration c;
    ok = parse_bof_configuration(m, c, &e);
  }
  else if(is_icc_spec(m))
  {
    Icc_options o;
    ok = parse_icc_options(m, o, &e);
  }
  else if(is_hks_spec(m))
  {
    Hks_options h;
    ok = parse_hks_options(m, h, &e);
  }
  else if(m == "shapedna")
    ok = true;
  else
    return "unknown method '" + m + "' (known: " BOF_BENCHMARK_METHOD_LIST ")";
  return ok ? std::string() : "bad method '" + m + "': " + e;
}

inline bool method_needs_curves(const std::string& m) { return is_bof_spec(m) || is_icc_spec(m); }

// Whether the library's index has `spec` (Method_registry): the benchmark then trains the
// library's encoder on the database and scores the distances between the vectors, so partial and
// combined queries are encoded against the database's training (out-of-sample). The pairwise
// variants (icc, dist=chi2, the HKS time-scale search, k-medoids) run the batch code, on the
// database and the queries together (transductive).
inline bool has_vector_form(const std::string& spec)
{
  if(spec == "shapedna" || spec == "hks-bof") return true;
  if(!is_bof_spec(spec)) return false;
  try
  {
    CGAL_bof::Bof_encoder::configuration(spec);
    return true;
  }
  catch(const CGAL_bof::Invalid_input&)
  {
    return false;
  }
}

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

// A model of the benchmark: the library's per-model description (name, preparation report,
// eigenbasis, curves, and with --fill-holes the eigenbasis of the closed query in
// `spectral_basis`) and what the benchmark keeps beside it.
struct Model_data : CGAL_bof::Shape_description
{
  std::string mesh_file;
  std::size_t class_index = 0;
  bool ok = false;
  std::string error;
  std::uint64_t eigenbasis_key = 0; // key of the mesh in the run cache
  std::uint64_t spectral_key = 0;   // --fill-holes: key of the closed mesh
  CGAL_bof::Hole_filling_report hole_filling;

  bool has_spectral_basis() const { return spectral_basis.number_of_vertices() > 0; }
  // The key of what the methods compute from: the eigenbasis (and the curves, a function of it
  // and the build), and the closed eigenbasis if there is one.
  std::uint64_t method_input_key() const
  {
    if(!has_spectral_basis()) return eigenbasis_key;
    CGAL_bof::internal::Fnv1a h;
    h.add_value(eigenbasis_key);
    h.add_value(spectral_key);
    return h.value();
  }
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

  nlohmann::ordered_json curve_statistics_json() const
  {
    std::vector<std::size_t> n, fp;
    std::size_t open = 0, tiny = 0, empty = 0;
    for(const Model_data& m : models)
      if(m.ok && with_curves)
      {
        n.push_back(m.curves.size());
        fp.push_back(m.number_of_feature_points);
        open += m.curve_statistics.open_loops_dropped;
        tiny += m.curve_statistics.tiny_loops_dropped;
        empty += m.curve_statistics.empty_levels;
      }
    if(n.empty()) return nullptr;
    std::sort(n.begin(), n.end());
    std::sort(fp.begin(), fp.end());
    return nlohmann::ordered_json{{"min", n.front()}, {"median", n[n.size() / 2]}, {"max", n.back()},
                                  {"feature_points_min", fp.front()}, {"feature_points_median", fp[fp.size() / 2]},
                                  {"feature_points_max", fp.back()}, {"open_loops_dropped", open},
                                  {"tiny_loops_dropped", tiny}, {"empty_levels", empty}};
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

// Stage 1 on a prepared mesh: the eigenbasis, from the run cache when resuming and valid.
inline void eigenbasis_stage(const Mesh& mesh, Model_data& m, const Options& opt, Run_cache& cache)
{
  namespace bp = CGAL_bof::parameters;
  const auto np = bp::number_of_eigenpairs(opt.eigenpairs);
  m.eigenbasis_key = CGAL_bof::eigenbasis_fingerprint(mesh, np);
  if(cache.load_eigenbasis(m.eigenbasis_key, m.basis) == Run_cache::Status::LOADED &&
     m.basis.number_of_vertices() == mesh.number_of_vertices() && m.basis.size() == opt.eigenpairs)
    return;
  m.basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(mesh, np);
  cache.store_eigenbasis(m.eigenbasis_key, m.basis);
}

// Stages 2-4 on a prepared mesh whose eigenbasis is in `m`: the closed curves, from the run cache
// when resuming and valid. A mesh without any closed curve is marked unusable, with the reason.
inline void curves_stage(const Mesh& mesh, Model_data& m, Run_cache& cache)
{
  namespace bp = CGAL_bof::parameters;
  Cached_curves c;
  const std::uint64_t key = cache.curves_key(m.eigenbasis_key);
  if(cache.load_curves(key, c) != Run_cache::Status::LOADED)
  {
    std::vector<Mesh::Vertex_index> fp;
    CGAL_bof::extract_shape_curves(mesh, m.basis, std::back_inserter(c.curves),
                                   bp::feature_points_output(std::back_inserter(fp)).curve_statistics(&c.statistics));
    c.feature_points = fp.size();
    cache.store_curves(key, c);
  }
  m.curves = std::move(c.curves);
  m.curve_statistics = std::move(c.statistics);
  m.number_of_feature_points = c.feature_points;
  if(m.curves.empty())
  {
    m.ok = false;
    m.error = "no closed curve could be extracted (" + std::to_string(m.curve_statistics.open_loops_dropped) +
              " open and " + std::to_string(m.curve_statistics.tiny_loops_dropped) + " tiny loops dropped)";
  }
}

// Records an exception of a per-model stage in the model (it is then skipped and reported).
inline void record_failure(Model_data& m, const std::exception& e)
{
  m.ok = false;
  const auto* invalid = dynamic_cast<const CGAL_bof::Invalid_input*>(&e);
  m.error = invalid ? invalid->reason() : e.what();
}

// Stages 0-4 for every model, one model per thread; a model that fails is kept with its error.
inline Collection describe_models(const CGAL_bof::Dataset& dataset, const Options& opt, Stage_seconds& seconds,
                                  Run_cache& cache)
{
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
        m.preparation = read_model_mesh(opt, m.mesh_file, meshes[i]);
        const auto b = std::chrono::steady_clock::now();
        eigenbasis_stage(meshes[i], m, opt, cache);
        const auto c = std::chrono::steady_clock::now();
        prep_seconds[i] = seconds_between(a, b);
        eigen_seconds[i] = seconds_between(b, c);
        m.ok = true;
      }
      catch(const std::exception& e)
      {
        record_failure(m, e);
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
        curves_stage(meshes[i], m, cache);
      }
      catch(const std::exception& e)
      {
        record_failure(m, e);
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

inline Method_output run_hks_bof(const std::string& spec, const Collection& col, const std::vector<std::size_t>& ok,
                                 const Options& opt)
{
  namespace bp = CGAL_bof::parameters;
  Hks_options hks;
  std::string error;
  if(!parse_hks_options(spec, hks, &error)) throw std::runtime_error("bad method '" + spec + "': " + error);
  Method_output out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bases;
  for(std::size_t i : ok) bases.push_back(&col.models[i].spectral());
  const CGAL_bof::Hks_vocabulary voc = CGAL_bof::build_hks_vocabulary(
      bases, bp::random_seed(static_cast<unsigned>(opt.seed)).number_of_threads(opt.threads));
  const auto t1 = std::chrono::steady_clock::now();
  out.distances = CGAL_bof::compute_hks_distance_matrix(bases, voc, bp::time_scale_range(hks.range).partial_tolerance(hks.tolerance).number_of_threads(opt.threads));
  out.seconds.vocabulary = seconds_between(t0, t1);
  out.seconds.descriptors = seconds_between(t1, std::chrono::steady_clock::now()); // histograms and distances
  out.notes = "HKS at 16 log-spaced times, 64 words, soft assignment, L1";
  if(hks.range > 1) out.notes += ", time scales searched up to " + std::to_string(hks.range);
  if(hks.tolerance > 0) out.notes += ", partial tolerance " + std::to_string(hks.tolerance);
  return out;
}

inline Method_output run_bof(const std::string& spec, const Collection& col, const std::vector<std::size_t>& ok,
                             const Options& opt, CGAL_bof::Bof_shared_work& shared)
{
  namespace bp = CGAL_bof::parameters;
  CGAL_bof::Bof_configuration cfg;
  std::string error;
  if(!parse_bof_configuration(spec, cfg, &error)) throw std::runtime_error("bad method '" + spec + "': " + error);
  Method_output out;
  out.notes = cfg.describe();
  if(cfg.clustering == CGAL_bof::Clustering_method::TANGENT_KMEANS && shared.embeddings.count(cfg.embedding_key()))
    out.notes += " (tangent embedding shared with an earlier method of this run)";
  if(cfg.hks_fusion > 0 && shared.hks_distances.count({cfg.hks_time_scale_range, cfg.hks_partial_tolerance}))
    out.notes += " (HKS distances shared with an earlier method of this run)";
  std::vector<std::vector<CGAL_bof::Closed_curve_3>> curves;
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bases;
  std::size_t total = 0;
  for(std::size_t i : ok)
  {
    curves.push_back(col.models[i].curves);
    bases.push_back(&col.models[i].spectral());
    total += col.models[i].curves.size();
  }
  Progress progress("alignment to the mean shape", total, opt.quiet);
  CGAL_bof::Bof_timings t;
  out.distances = CGAL_bof::compute_bof_distance_matrix(
      curves, bases, cfg,
      bp::random_seed(static_cast<unsigned>(opt.seed)).number_of_threads(opt.threads)
          .progress_callback(std::function<void(std::size_t, std::size_t)>([&progress](std::size_t d, std::size_t n) { progress.set(d, n); })),
      &shared, &t);
  progress.finish();
  out.seconds.vocabulary = t.vocabulary;
  out.seconds.descriptors = t.descriptors;
  out.seconds.matching = t.matching;
  return out;
}

// ICC: the tangent embedding of the curves is the one of the bag of closed curves (same curves in
// the same order, same aligner, same seed): taken from `shared` when an earlier method of the run
// computed it, else computed here and left in `shared` for the later ones. Its time is reported
// as "descriptors" (the tangent vectors are ICC's per-curve descriptors), the all-pairs matching
// as "matching".
inline Method_output run_icc(const std::string& spec, const Collection& col, const std::vector<std::size_t>& ok,
                             const Options& opt, CGAL_bof::Bof_shared_work& shared)
{
  namespace bp = CGAL_bof::parameters;
  Icc_options icc;
  std::string error;
  if(!parse_icc_options(spec, icc, &error)) throw std::runtime_error("bad method '" + spec + "': " + error);
  Method_output out;
  out.notes = icc.describe();
  std::vector<std::vector<const CGAL_bof::Closed_curve_3*>> curves;
  std::vector<const CGAL_bof::Closed_curve_3*> all;
  for(std::size_t i : ok)
  {
    curves.emplace_back();
    for(const auto& c : col.models[i].curves)
    {
      curves.back().push_back(&c);
      all.push_back(&c);
    }
  }
  const unsigned seed = static_cast<unsigned>(opt.seed);
  const CGAL_bof::Curve_tangent_embedding* embedding = nullptr;
  if(icc.mode == CGAL_bof::Icc_distance_mode::TANGENT_APPROXIMATION)
  {
    const CGAL_bof::Bof_configuration alignment; // the default alignment, as bof's
    auto it = shared.embeddings.find(alignment.embedding_key());
    if(it == shared.embeddings.end())
    {
      Progress progress("alignment to the mean shape", all.size(), opt.quiet);
      const auto t0 = std::chrono::steady_clock::now();
      const CGAL_bof::Elastic_closed_curve_distance distance = alignment.embedding_aligner();
      it = shared.embeddings
               .emplace(alignment.embedding_key(),
                        CGAL_bof::compute_curve_tangent_embedding(
                            all, bp::curve_distance(distance).random_seed(seed).number_of_threads(opt.threads).progress_callback(
                                     std::function<void(std::size_t, std::size_t)>(
                                         [&progress](std::size_t d, std::size_t n) { progress.set(d, n); }))))
               .first;
      progress.finish();
      out.seconds.descriptors = seconds_between(t0, std::chrono::steady_clock::now());
    }
    else
      out.notes += " (tangent embedding shared with an earlier method of this run)";
    embedding = &it->second;
  }
  Progress progress("icc matching", curves.size(), opt.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  out.distances = CGAL_bof::compute_icc_distance_matrix(
      curves, bp::curve_matching(icc.matching)
                  .empty_level_penalty(icc.penalty)
                  .icc_distance_mode(icc.mode)
                  .tangent_embedding(embedding)
                  .random_seed(seed)
                  .number_of_threads(opt.threads)
                  .progress_callback(std::function<void(std::size_t, std::size_t)>(
                      [&progress](std::size_t d, std::size_t n) { progress.set(d, n); })));
  progress.finish();
  out.seconds.matching = seconds_between(t0, std::chrono::steady_clock::now());
  return out;
}

// The library's encoders of the run, trained on the database (the usable complete models, in
// order) once per method and used for the database and for every partial or combined query;
// `work` shares the tangent embedding of the database's curves between the bof variants.
struct Trained_methods
{
  std::map<std::string, std::shared_ptr<const CGAL_bof::Shape_encoder>> encoders;
  CGAL_bof::Bof_shared_work work;
  std::vector<std::uint64_t> training_keys; // the models all of them were trained on (method_input_key)
};

// A method of the library's index on the models `ok` of `col`: the encoder trained on the first
// `training` of them (from `trained` if already trained), every model encoded (the training
// models' vectors are those computed while training), the distances between the vectors.
inline Method_output run_vector_method(const std::string& name, const Collection& col, const std::vector<std::size_t>& ok,
                                       std::size_t training, const Options& opt, Trained_methods& trained)
{
  Method_output out;
  std::vector<const CGAL_bof::Shape_description*> models;
  for(std::size_t i : ok) models.push_back(&col.models[i]);
  std::vector<std::uint64_t> keys;
  for(std::size_t k = 0; k < training; ++k) keys.push_back(col.models[ok[k]].method_input_key());
  if(trained.training_keys.empty()) trained.training_keys = keys;
  else if(trained.training_keys != keys)
    throw std::logic_error("run_vector_method: trained methods reused on another training set"); // a bug of the caller
  const auto t0 = std::chrono::steady_clock::now();
  auto it = trained.encoders.find(name);
  if(it == trained.encoders.end())
  {
    const bool embedded = trained.work.embeddings.size() > 0;
    const std::vector<const CGAL_bof::Shape_description*> set(models.begin(), models.begin() + std::ptrdiff_t(training));
    Progress progress(is_bof_spec(name) ? "alignment to the mean shape" : "training " + name, 0, opt.quiet);
    CGAL_bof::Training_options to;
    to.seed = static_cast<unsigned>(opt.seed);
    to.number_of_threads = opt.threads;
    to.progress = [&progress](std::size_t d, std::size_t n) { progress.set(d, n); };
    std::shared_ptr<const CGAL_bof::Shape_encoder> e =
        is_bof_spec(name) ? CGAL_bof::Bof_encoder::train(set, name, to, &trained.work)
                          : CGAL_bof::Method_registry::instance().train(set, name, to);
    progress.finish();
    if(is_bof_spec(name) && embedded && trained.work.embeddings.size() == 1)
      out.notes = " (tangent embedding shared with an earlier method of this run)";
    it = trained.encoders.emplace(name, std::move(e)).first;
  }
  else
    out.notes = " (encoder trained by an earlier run of this method on the same database)";
  const CGAL_bof::Shape_encoder& encoder = *it->second;
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<std::vector<float>>& given = encoder.training_vectors();
  std::vector<std::vector<float>> x(models.size());
  CGAL_bof::internal::parallel_for(models.size(), opt.threads, [&](std::size_t i) {
    if(i < training && given.size() == training) x[i] = given[i];
    else x[i] = encoder.encode(*models[i]);
  });
  const auto t2 = std::chrono::steady_clock::now();
  std::vector<const float*> rows;
  for(const auto& v : x) rows.push_back(v.data());
  out.distances = CGAL_bof::vector_distance_matrix(rows, encoder.dimension(), encoder.metric(), opt.threads);
  out.seconds.vocabulary = seconds_between(t0, t1);
  out.seconds.descriptors = seconds_between(t1, t2);
  out.seconds.matching = seconds_between(t2, std::chrono::steady_clock::now());
  std::ostringstream notes;
  if(is_bof_spec(name)) notes << CGAL_bof::Bof_encoder::configuration(name).describe() << "; ";
  notes << "the library's index method " << encoder.specification() << " (" << CGAL_bof::Method_registry::instance().summary(encoder.method())
        << "): " << encoder.dimension() << " floats per model, " << (encoder.metric() == CGAL_bof::Vector_metric::L1 ? "L1" : "L2")
        << "; trained on " << training << " models";
  if(models.size() > training) notes << ", " << models.size() - training << " queries encoded against it (out-of-sample)";
  out.notes = notes.str() + out.notes;
  return out;
}

inline Method_output run_method(const std::string& name, const Collection& col, const std::vector<std::size_t>& ok,
                                const Options& opt, CGAL_bof::Bof_shared_work& shared, Trained_methods& trained,
                                std::size_t training)
{
  if(has_vector_form(name)) return run_vector_method(name, col, ok, training, opt, trained);
  if(training != ok.size())
    throw std::logic_error("run_method: the pairwise method " + name + " has no out-of-sample form");
  if(is_hks_spec(name))
  {
    Method_output o = run_hks_bof(name, col, ok, opt);
    Hks_options hks;
    parse_hks_options(name, hks);
    shared.hks_distances.emplace(hks.key(), o.distances);
    return o;
  }
  if(is_bof_spec(name)) return run_bof(name, col, ok, opt, shared);
  if(is_icc_spec(name)) return run_icc(name, col, ok, opt, shared);
  throw std::runtime_error("method '" + name + "' is not available in this build yet");
}

// run_method() through the run cache: the distance matrix of `name` on the models `ok` of `col`
// is read from the cache when resuming and an entry for exactly these models (by their cache
// keys, in this order), this seed and this build is valid; otherwise it is computed and stored.
inline Method_output run_method_cached(const std::string& name, const Collection& col, const std::vector<std::size_t>& ok,
                                       const Options& opt, CGAL_bof::Bof_shared_work& shared, Trained_methods& trained,
                                       Run_cache& cache, std::size_t training)
{
  std::vector<std::uint64_t> keys;
  for(std::size_t i : ok) keys.push_back(col.models[i].method_input_key());
  const std::string what = has_vector_form(name) ? name + " trained on " + std::to_string(training) : name;
  const std::uint64_t key = cache.method_key(what, opt.seed, opt.eigenpairs, keys);
  Cached_method c;
  if(cache.load_method(key, ok.size(), c) == Run_cache::Status::LOADED)
  {
    Method_output out;
    out.distances = std::move(c.distances);
    out.seconds.descriptors = c.seconds[0];
    out.seconds.vocabulary = c.seconds[1];
    out.seconds.matching = c.seconds[2];
    out.notes = c.notes + " (distances read from the run cache; times of the run that computed them)";
    Hks_options hks;
    if(!has_vector_form(name) && parse_hks_options(name, hks)) shared.hks_distances.emplace(hks.key(), out.distances);
    return out;
  }
  Method_output out = run_method(name, col, ok, opt, shared, trained, training);
  c.distances = out.distances;
  c.seconds[0] = out.seconds.descriptors;
  c.seconds[1] = out.seconds.vocabulary;
  c.seconds[2] = out.seconds.matching;
  c.notes = out.notes;
  cache.store_method(key, c);
  return out;
}

} // namespace bof_benchmark

#endif // CGAL_BOF_BENCHMARK_METHODS_H
