// Partial and combined queries of bof_benchmark (the seed paper's §7; included by bof_benchmark.cpp).
//
// --partial F[,F...] [--partial-mode ball|plane|grow]: for every usable model of the dataset, a
// query is cut from it by make_partial_model() (the removed fraction F of the area; seed: --seed
// and the model's index), prepared like any input mesh (largest component, unit area), and run
// through stages 1–4. Each method then computes its distances on the joint collection "database
// (the complete models) + queries" — the vocabularies of bof and hks-bof are therefore built,
// without labels, from the curves / signatures of both — and the Q × N block "queries × database"
// is scored with evaluate_query_retrieval(), the complete original of each query being excluded
// from its ranking. A query that cannot be made (the remaining part too small, ...) or that yields
// no curve is reported and skipped. OUT/queries_<mode>_<fraction>.tsv lists, per method and query,
// its class, its nearest model and the rank of the first model of its class.
//
// --fill-holes: the spectral descriptors of a partial query (ShapeDNA, the HKS bag of features,
// the HKS part of bof) are computed on its cut closed by fill_holes() (a second eigenbasis, of the
// closed mesh); its closed curves stay those of the cut mesh, whose boundary the mapping function
// treats as an extremity (curves on the filled mesh were measured worse: doc/preparation.md). The
// mode is then reported as "<mode>-filled".
//
// --combined: for each class c (in .cla order), one query joins a model of class c and a model of
// class c+1 (cyclically; the models drawn from --seed) with make_combined_model(); for every method
// the rank of the first model of each of the two classes is reported (1 = first result), with the
// first 5 results; combined.svg shows the first 5 queries and their first 5 results (first method).
#ifndef CGAL_BOF_BENCHMARK_PARTIAL_H
#define CGAL_BOF_BENCHMARK_PARTIAL_H

#include "bof_benchmark_methods.h"

#include <CGAL_bof/Datasets/make_combined_model.h>
#include <CGAL_bof/Datasets/make_partial_model.h>
#include <CGAL_bof/Preparation/fill_holes.h>
#include <CGAL_bof/IO/internal/simplify_for_drawing.h>
#include <CGAL_bof/IO/write_mesh_svg_grid.h>
#include <CGAL_bof/Preparation/prepare_triangle_mesh.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/internal/random.h>


#include <filesystem>
#include <fstream>
#include <iomanip>

namespace bof_benchmark {

struct Query_set
{
  std::string label;                 // "ball 0.2", "combined"
  Collection queries;                // the usable queries have ok == true
  std::vector<std::size_t> original; // per query: index into the database order (ok), or none
  std::vector<std::size_t> second;   // combined: the second model (index into ok)
  std::vector<Mesh> meshes;          // combined: the prepared query meshes (for combined.svg)
  double mean_removed_fraction = 0;
};

struct Query_method_result
{
  std::string method;
  CGAL_bof::Retrieval_scores psb, paper;
  std::vector<std::pair<std::size_t, std::size_t>> combined_ranks; // per usable combined query
  std::vector<std::vector<std::size_t>> combined_top;              // per usable combined query: first 5 (indices into ok)
  double seconds = 0;
  bool out_of_sample = false; // queries encoded against the database's training (else transductive)
};

// A query mesh made by `make` (partial or combined), prepared like any input, through stages 1-4
// (through the run cache); a failure is recorded in the query (it is then skipped and reported).
// The prepared mesh is copied to `prepared` if given.
template <class MakeMesh>
void describe_query(Model_data& q, const Options& opt, bool with_curves, Run_cache& cache, const MakeMesh& make,
                    Mesh* prepared = nullptr)
{
  try
  {
    Mesh mesh;
    make(mesh);
    Model_data filled;
    const bool fill = opt.fill_holes && !CGAL::is_closed(mesh);
    if(fill)
    {
      // The spectral descriptors on the closed mesh; the curves (below) on the cut one.
      Mesh closed = mesh;
      q.hole_filling = CGAL_bof::fill_holes(closed);
      CGAL_bof::prepare_triangle_mesh(closed);
      eigenbasis_stage(closed, filled, opt, cache);
    }
    q.preparation = CGAL_bof::prepare_triangle_mesh(mesh);
    if(prepared) *prepared = mesh;
    eigenbasis_stage(mesh, q, opt, cache);
    if(fill)
    {
      q.spectral_basis = std::move(filled.basis);
      q.spectral_key = filled.eigenbasis_key;
    }
    q.ok = true;
    if(with_curves) curves_stage(mesh, q, cache);
  }
  catch(const std::exception& e)
  {
    record_failure(q, e);
  }
}

// The partial queries of one mode and fraction.
inline Query_set make_partial_queries(const Collection& database, const std::vector<std::size_t>& ok,
                                      CGAL_bof::Partial_mode mode, double fraction, const Options& opt, Run_cache& cache)
{
  namespace bp = CGAL_bof::parameters;
  Query_set set;
  set.label = std::string(CGAL_bof::partial_mode_name(mode)) + (opt.fill_holes ? "-filled" : "") + " " +
              std::to_string(fraction).substr(0, 4);
  set.queries.with_curves = database.with_curves;
  set.queries.models.resize(ok.size());
  set.original.resize(ok.size());
  std::vector<double> removed(ok.size(), 0);
  Progress progress("partial " + set.label, ok.size(), opt.quiet);
  CGAL_bof::internal::parallel_for(ok.size(), opt.threads, [&](std::size_t k) {
    const Model_data& src = database.models[ok[k]];
    Model_data& q = set.queries.models[k];
    q.name = src.name + "-partial";
    q.mesh_file = src.mesh_file;
    q.class_index = src.class_index;
    set.original[k] = k;
    describe_query(q, opt, set.queries.with_curves, cache, [&](Mesh& part) {
      Mesh mesh;
      read_model_mesh(opt, src.mesh_file, mesh);
      removed[k] = CGAL_bof::make_partial_model(
                       mesh, mode, fraction, part,
                       bp::random_seed(static_cast<unsigned>(opt.seed * 1000003u + ok[k])).eigenbasis(&src.basis))
                       .removed_fraction;
    });
    progress.tick();
  });
  progress.finish();
  std::size_t n = 0;
  for(std::size_t k = 0; k < ok.size(); ++k)
    if(set.queries.models[k].ok) { set.mean_removed_fraction += removed[k]; ++n; }
  if(n) set.mean_removed_fraction /= double(n);
  return set;
}

// One combined query per class: a model of class c joined with a model of class c+1.
inline Query_set make_combined_queries(const Collection& database, const std::vector<std::size_t>& ok,
                                       std::size_t number_of_classes, const Options& opt, Run_cache& cache)
{
  Query_set set;
  set.label = "combined";
  set.queries.with_curves = database.with_curves;
  std::vector<std::vector<std::size_t>> by_class(number_of_classes);
  for(std::size_t k = 0; k < ok.size(); ++k) by_class[database.models[ok[k]].class_index].push_back(k);
  std::vector<std::size_t> classes;
  for(std::size_t c = 0; c < number_of_classes; ++c)
    if(!by_class[c].empty()) classes.push_back(c);
  if(classes.size() < 2) return set;
  CGAL_bof::internal::Random rng(opt.seed + 7);
  for(std::size_t j = 0; j < classes.size(); ++j)
  {
    const auto& A = by_class[classes[j]];
    const auto& B = by_class[classes[(j + 1) % classes.size()]];
    set.original.push_back(A[static_cast<std::size_t>(rng.below(A.size()))]);
    set.second.push_back(B[static_cast<std::size_t>(rng.below(B.size()))]);
  }
  set.queries.models.resize(set.original.size());
  set.meshes.resize(set.original.size());
  Progress progress("combined", set.original.size(), opt.quiet);
  CGAL_bof::internal::parallel_for(set.original.size(), opt.threads, [&](std::size_t k) {
    const Model_data& a = database.models[ok[set.original[k]]];
    const Model_data& b = database.models[ok[set.second[k]]];
    Model_data& q = set.queries.models[k];
    q.name = a.name + "+" + b.name;
    q.mesh_file = a.mesh_file + " + " + b.mesh_file;
    q.class_index = a.class_index;
    describe_query(q, opt, set.queries.with_curves, cache, [&](Mesh& joined) {
      Mesh ma, mb;
      read_model_mesh(opt, a.mesh_file, ma);
      read_model_mesh(opt, b.mesh_file, mb);
      CGAL_bof::make_combined_model(ma, mb, joined);
    }, &set.meshes[k]);
    progress.tick();
  });
  progress.finish();
  return set;
}

// Scores the usable queries against the database with every method: the index methods encode
// them against the database's training (out-of-sample), the pairwise ones run on database +
// queries together (transductive).
// The database's models are moved into the joint collection and moved back.
inline std::vector<Query_method_result> evaluate_queries(Collection& database, const std::vector<std::size_t>& ok,
                                                         Query_set& set, const std::vector<std::string>& class_names,
                                                         const Options& opt, Trained_methods& trained, Run_cache& cache)
{
  std::vector<std::size_t> usable;
  for(std::size_t k = 0; k < set.queries.models.size(); ++k)
    if(set.queries.models[k].ok) usable.push_back(k);
  std::vector<Query_method_result> results;
  if(usable.empty()) return results;
  const std::size_t n = ok.size(), q = usable.size();
  Collection joint;
  joint.with_curves = database.with_curves;
  joint.models.reserve(n + q);
  for(std::size_t i : ok) joint.models.push_back(std::move(database.models[i]));
  for(std::size_t k : usable) joint.models.push_back(std::move(set.queries.models[k]));
  std::vector<std::size_t> all(n + q);
  for(std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  auto restore = [&]() {
    for(std::size_t j = 0; j < n; ++j) database.models[ok[j]] = std::move(joint.models[j]);
    for(std::size_t j = 0; j < q; ++j) set.queries.models[usable[j]] = std::move(joint.models[n + j]);
  };
  std::vector<std::string> db_labels, q_labels;
  for(std::size_t j = 0; j < n; ++j) db_labels.push_back(class_names[joint.models[j].class_index]);
  for(std::size_t j = 0; j < q; ++j) q_labels.push_back(class_names[joint.models[n + j].class_index]);
  std::vector<std::size_t> excluded;
  if(set.second.empty())
    for(std::size_t k : usable) excluded.push_back(set.original[k]);
  // Partial queries: one line per query and method in OUT/queries_<mode>_<fraction>.tsv.
  std::ofstream per_query;
  if(set.second.empty())
  {
    std::string file = "queries_" + set.label + ".tsv";
    std::replace(file.begin(), file.end(), ' ', '_');
    per_query.open((std::filesystem::path(opt.out) / file).string());
    per_query << "method\tquery\tclass\tnearest\tnearest_class\tfirst_correct_rank\n";
  }
  try
  {
    // The pairwise methods run on the joint collection (their tangent embedding and HKS distances
    // computed once for it); the index methods encode the queries with the encoders trained on
    // the database (the first n models of the joint collection).
    CGAL_bof::Bof_shared_work shared;
    for(const std::string& name : opt.methods)
    {
      Query_method_result r;
      r.method = name;
      r.out_of_sample = has_vector_form(name);
      const auto t0 = std::chrono::steady_clock::now();
      const Eigen::MatrixXd D = run_method_cached(name, joint, all, opt, shared, trained, cache, has_vector_form(name) ? n : all.size()).distances;
      r.seconds = seconds_between(t0, std::chrono::steady_clock::now());
      const Eigen::MatrixXd cross = D.bottomLeftCorner(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(n));
      if(set.second.empty())
      {
        r.psb = CGAL_bof::evaluate_query_retrieval(cross, q_labels, db_labels, excluded);
        r.paper = CGAL_bof::evaluate_query_retrieval(cross, q_labels, db_labels, excluded,
                                                     CGAL_bof::parameters::include_query(true));
        for(std::size_t j = 0; j < q; ++j)
        {
          std::vector<std::size_t> order;
          for(std::size_t i = 0; i < n; ++i)
            if(i != excluded[j]) order.push_back(i);
          std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cross(j, a) < cross(j, b); });
          std::size_t first = 0;
          for(std::size_t rank = 0; rank < order.size() && !first; ++rank)
            if(db_labels[order[rank]] == q_labels[j]) first = rank + 1;
          per_query << name << '\t' << joint.models[n + j].name << '\t' << q_labels[j] << '\t'
                    << joint.models[order[0]].name << '\t' << db_labels[order[0]] << '\t' << first << '\n';
        }
      }
      else
        for(std::size_t j = 0; j < q; ++j)
        {
          std::vector<std::size_t> order(n);
          for(std::size_t i = 0; i < n; ++i) order[i] = i;
          std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cross(j, a) < cross(j, b); });
          const std::size_t ca = joint.models[set.original[usable[j]]].class_index;
          const std::size_t cb = joint.models[set.second[usable[j]]].class_index;
          std::size_t ra = 0, rb = 0;
          for(std::size_t rank = 0; rank < n; ++rank)
          {
            const std::size_t c = joint.models[order[rank]].class_index;
            if(!ra && c == ca) ra = rank + 1;
            if(!rb && c == cb) rb = rank + 1;
          }
          r.combined_ranks.emplace_back(ra, rb);
          r.combined_top.emplace_back(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(5, n)));
        }
      results.push_back(std::move(r));
    }
  }
  catch(...)
  {
    restore();
    throw;
  }
  restore();
  return results;
}

// Complete models never seen by the index (--held-out K): the usable models split into K folds,
// stratified (the j-th model of each class goes to fold j mod K); for each fold, every index
// method is trained on the other folds and the fold's models are queried against them. The
// scores are the micro averages over all queries of all folds, each query ranked against the
// training models of its fold (so its class has |C| - |C|/K models there, not |C| - 1).
// The micro averages of several sets of queries pooled (each weighted by its counted queries).
struct Pooled_scores
{
  CGAL_bof::Retrieval_measures psb, paper;
  std::size_t psb_queries = 0, paper_queries = 0;

  static void add_to(CGAL_bof::Retrieval_measures& m, std::size_t& n, const CGAL_bof::Retrieval_scores& s)
  {
    const double w = double(s.number_of_counted_queries);
    m.nn += w * s.nn;
    m.ft += w * s.ft;
    m.st += w * s.st;
    m.e += w * s.e;
    m.dcg += w * s.dcg;
    n += s.number_of_counted_queries;
  }
  static void divide(CGAL_bof::Retrieval_measures& m, std::size_t n)
  {
    const double w = n ? 1.0 / double(n) : 0.0;
    m.nn *= w;
    m.ft *= w;
    m.st *= w;
    m.e *= w;
    m.dcg *= w;
  }
  void add(const CGAL_bof::Retrieval_scores& a, const CGAL_bof::Retrieval_scores& b)
  {
    add_to(psb, psb_queries, a);
    add_to(paper, paper_queries, b);
  }
  void finish()
  {
    divide(psb, psb_queries);
    divide(paper, paper_queries);
  }
};

struct Held_out_result
{
  std::string method;
  Pooled_scores scores;
  double seconds = 0;
};

inline std::vector<Held_out_result> evaluate_held_out(const Collection& database, const std::vector<std::size_t>& ok,
                                                      const std::vector<std::string>& labels, std::size_t folds,
                                                      const Options& opt)
{
  std::vector<std::size_t> fold(ok.size());
  std::map<std::string, std::size_t> seen;
  for(std::size_t k = 0; k < ok.size(); ++k) fold[k] = seen[labels[k]]++ % folds;
  std::vector<Held_out_result> out;
  for(const std::string& name : opt.methods)
    if(has_vector_form(name)) out.push_back(Held_out_result{name, {}, 0});
  for(std::size_t f = 0; f < folds; ++f)
  {
    std::vector<std::size_t> order, test; // the fold's training models first, then its queries
    for(std::size_t k = 0; k < ok.size(); ++k)
      if(fold[k] != f) order.push_back(ok[k]);
    const std::size_t n = order.size();
    for(std::size_t k = 0; k < ok.size(); ++k)
      if(fold[k] == f) { order.push_back(ok[k]); test.push_back(k); }
    if(test.empty() || n == 0) continue;
    std::vector<std::string> db_labels, q_labels;
    for(std::size_t k = 0; k < ok.size(); ++k)
      if(fold[k] != f) db_labels.push_back(labels[k]);
    for(std::size_t k : test) q_labels.push_back(labels[k]);
    if(!opt.quiet) std::cerr << "[held out] fold " << f + 1 << "/" << folds << ": " << test.size() << " queries, " << n << " training models\n";
    Trained_methods trained; // per fold: the bof variants share the fold's tangent embedding
    for(std::size_t m = 0; m < out.size(); ++m)
    {
      const auto t0 = std::chrono::steady_clock::now();
      const Eigen::MatrixXd D = run_vector_method(out[m].method, database, order, n, opt, trained).distances;
      out[m].seconds += seconds_between(t0, std::chrono::steady_clock::now());
      const Eigen::MatrixXd cross = D.bottomLeftCorner(Eigen::Index(test.size()), Eigen::Index(n));
      const CGAL_bof::Retrieval_scores psb = CGAL_bof::evaluate_query_retrieval(cross, q_labels, db_labels, std::vector<std::size_t>());
      const CGAL_bof::Retrieval_scores paper =
          CGAL_bof::evaluate_query_retrieval(cross, q_labels, db_labels, std::vector<std::size_t>(),
                                             CGAL_bof::parameters::include_query(true));
      out[m].scores.add(psb, paper);
    }
  }
  for(Held_out_result& r : out) r.scores.finish();
  return out;
}

// NN and FT (PSB) against the removed fraction, one colour per method (NN solid, FT dashed).
inline void write_partial_svg(const std::string& file, const std::string& title, const std::vector<double>& fractions,
                              const std::vector<std::string>& methods,
                              const std::map<std::string, std::vector<std::pair<double, double>>>& nn_ft)
{
  const double W = 640, H = 420, L = 60, R = 170, T = 40, B = 50;
  const double fmax = fractions.empty() ? 1 : std::max(0.05, *std::max_element(fractions.begin(), fractions.end()));
  auto X = [&](double f) { return L + (W - L - R) * f / fmax; };
  auto Y = [&](double v) { return H - B - (H - T - B) * v; };
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::ofstream s(file);
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << L << "' y='22' font-size='14'>" << title << "</text>\n";
  for(int i = 0; i <= 10; ++i)
  {
    const double v = i / 10.0;
    s << "<line x1='" << L << "' x2='" << W - R << "' y1='" << Y(v) << "' y2='" << Y(v) << "' stroke='#ddd'/>"
      << "<text x='" << L - 8 << "' y='" << Y(v) + 4 << "' text-anchor='end'>" << std::setprecision(2) << v << "</text>\n";
  }
  for(double f : fractions)
    s << "<text x='" << X(f) << "' y='" << H - B + 18 << "' text-anchor='middle'>" << f << "</text>\n";
  s << "<text x='" << X(0) << "' y='" << H - B + 18 << "' text-anchor='middle'>0</text>\n"
    << "<text x='" << (L + W - R) / 2 << "' y='" << H - 12 << "' text-anchor='middle'>removed fraction of the area</text>\n"
    << "<text x='16' y='" << (T + H - B) / 2 << "' transform='rotate(-90 16 " << (T + H - B) / 2
    << ")' text-anchor='middle'>NN (solid), FT (dashed), PSB convention</text>\n"
    << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B << "' fill='none' stroke='black'/>\n";
  for(std::size_t m = 0; m < methods.size(); ++m)
  {
    const auto it = nn_ft.find(methods[m]);
    if(it == nn_ft.end()) continue;
    const char* c = colours[m % 8];
    for(int which = 0; which < 2; ++which)
    {
      s << "<polyline fill='none' stroke='" << c << "' stroke-width='2'" << (which ? " stroke-dasharray='6 4'" : "") << " points='";
      for(std::size_t k = 0; k < it->second.size() && k < fractions.size(); ++k)
        s << X(fractions[k]) << ',' << Y(which ? it->second[k].second : it->second[k].first) << ' ';
      s << "'/>\n";
    }
    s << "<line x1='" << W - R + 12 << "' x2='" << W - R + 36 << "' y1='" << T + 16 + 18 * m << "' y2='" << T + 16 + 18 * m
      << "' stroke='" << c << "' stroke-width='2'/><text x='" << W - R + 42 << "' y='" << T + 20 + 18 * m << "'>" << methods[m]
      << "</text>\n";
  }
  s << "</svg>\n";
}

// A mesh as a panel of combined.svg, simplified by edge collapse (Lindstrom-Turk) to about
// `max_faces` faces (the full mesh if the simplification fails).
inline CGAL_bof::Svg_grid_panel simplified_panel(Mesh mesh, std::size_t max_faces)
{
  CGAL_bof::internal::simplify_for_drawing(mesh, max_faces);
  CGAL_bof::Svg_grid_panel p;
  CGAL_bof::internal::mesh_arrays(mesh, p.points, p.triangles);
  return p;
}

// combined.svg: the first `max_rows` usable combined queries, one per row: the query (tinted,
// framed, labelled with its two source models and the first ranks of their classes), then its
// first 5 results by `r`, each labelled with its rank, name and class (green: the query's first
// class, blue: its second class, grey: another class). The database meshes are simplified to
// `max_faces` faces, the queries to 1.5 times that.
inline void write_combined_svg(const std::string& file, const std::string& title, const Collection& database,
                               const std::vector<std::size_t>& ok, const Query_set& set, const Query_method_result& r,
                               const std::vector<std::string>& class_names, std::size_t max_rows, std::size_t max_faces)
{
  std::vector<CGAL_bof::Svg_grid_panel> panels;
  std::map<std::size_t, CGAL_bof::Svg_grid_panel> cache; // database panels by index into ok
  std::size_t j = 0;
  for(std::size_t k = 0; k < set.queries.models.size() && j < max_rows && j < r.combined_top.size(); ++k)
  {
    if(!set.queries.models[k].ok) continue;
    const Model_data& a = database.models[ok[set.original[k]]];
    const Model_data& b = database.models[ok[set.second[k]]];
    CGAL_bof::Svg_grid_panel q = simplified_panel(set.meshes[k], 3 * max_faces / 2);
    q.labels = {"query", a.name + " (" + class_names[a.class_index] + ")", "+ " + b.name + " (" + class_names[b.class_index] + ")",
                "first of each: " + std::to_string(r.combined_ranks[j].first) + ", " + std::to_string(r.combined_ranks[j].second)};
    q.mesh_color = Eigen::Vector3d(0.95, 0.80, 0.58);
    q.framed = true;
    panels.push_back(std::move(q));
    for(std::size_t pos = 0; pos < 5; ++pos)
    {
      if(pos >= r.combined_top[j].size())
      {
        panels.emplace_back();
        continue;
      }
      const std::size_t idx = r.combined_top[j][pos];
      auto it = cache.find(idx);
      if(it == cache.end())
      {
        Mesh mesh;
        CGAL_bof::read_triangle_mesh(database.models[ok[idx]].mesh_file, mesh);
        it = cache.emplace(idx, simplified_panel(std::move(mesh), max_faces)).first;
      }
      CGAL_bof::Svg_grid_panel p = it->second;
      const Model_data& m = database.models[ok[idx]];
      p.labels = {std::to_string(pos + 1) + ". " + m.name, class_names[m.class_index]};
      p.label_color = m.class_index == a.class_index ? "#1a7f1a" : m.class_index == b.class_index ? "#1f4fbf" : "#666666";
      panels.push_back(std::move(p));
    }
    ++j;
  }
  if(panels.empty()) return;
  CGAL_bof::Svg_rendering_options opt;
  opt.width = 180;
  opt.height = 220;
  CGAL_bof::write_mesh_svg_grid(file, panels, 6, title, opt);
}

// combined.svg with at most 5 rows, under `max_bytes`: the meshes are simplified further (from 400
// faces down to 100) until the file fits.
inline void write_combined_svg(const std::string& file, const std::string& title, const Collection& database,
                               const std::vector<std::size_t>& ok, const Query_set& set, const Query_method_result& r,
                               const std::vector<std::string>& class_names, std::uintmax_t max_bytes = 390000)
{
  static const std::size_t steps[] = {400, 300, 220, 160, 100};
  for(std::size_t faces : steps)
  {
    write_combined_svg(file, title, database, ok, set, r, class_names, 5, faces);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if(ec || size <= max_bytes) return;
  }
}

} // namespace bof_benchmark

#endif // CGAL_BOF_BENCHMARK_PARTIAL_H
