// bof_benchmark: the SHREC-style retrieval benchmark of CGAL_bof (DESIGN.md §5).
//
//   bof_benchmark [--dataset DIR] [--cla FILE] [--methods bof,bof-paper,icc,shapedna,hks-bof]
//                 [--threads N] [--seed S] [--out DIR] [--quiet] [--resume] [--cache DIR]
//                 [--no-cache] [--partial F,...] [--partial-mode M] [--fill-holes] [--combined]
//
// Per model (one model per thread): stage 0 (read + prepare), stage 1 (eigenbasis, computed once
// and shared by every method), stages 2-4 (closed curves, when a curve method is asked for).
// Per method: the methods of the library's index (bof, bof-paper and their vector-form variants,
// hks-bof, shapedna) are trained on the usable models through CGAL_bof::Method_registry /
// Bof_encoder, every model encoded, the distances taken between the vectors; the pairwise ones
// (icc, dist=chi2, the HKS time-scale search, k-medoids) run the batch code. Then the scores
// under the PSB convention and the paper's convention. Partial and combined queries are encoded
// against the training on the complete models (out-of-sample) for the index methods, and run
// with the complete models for the pairwise ones (transductive). Outputs in --out: results.json, table.md,
// <method>.matrix (PSB binary, rows in .cla order), pr_curves.csv, pr_curves.svg; with --partial
// partial.svg and queries_<mode>_<fraction>.tsv, with --combined combined.svg. What is computed (eigenbases, curves, the matrices
// of the methods) is written to the run cache as it goes (bof_benchmark_cache.h); --resume reads
// it back, so an interrupted run recomputes only what is missing (and any corrupt entry).
#include "bof_benchmark_partial.h"

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_pr_curves_svg.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Retrieval/psb_matrix.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace bof_benchmark;

namespace {

// The command line, parsed by CLI11 (chosen over Boost.Program_options for its subcommands,
// which the `bof` tool needs, and its validators; it costs about 5 s more per compiled file).
// Usage errors exit with status 2 and say what is wrong, then how to get the help.
[[noreturn]] void fail_usage(const std::string& message)
{
  std::cerr << "bof_benchmark: " << message << "\nRun with --help for the options.\n";
  std::exit(2);
}

Options parse(int argc, char** argv)
{
  Options o;
  CLI::App app("Scores 3D-model retrieval methods on a labelled dataset (SHREC / PSB conventions).\n"
               "Outputs in --out: results.json, table.md, <method>.matrix, pr_curves.csv, pr_curves.svg.",
               "bof_benchmark");
  app.get_formatter()->column_width(28);
  std::string methods = "bof", partial;
  app.add_option("--dataset", o.dataset,
                 "a dataset folder: meshes/ + a .cla or classes.csv (default: generate the synthetic default "
                 "dataset into OUT/synthetic and run on it)")
      ->type_name("DIR");
  app.add_option("--cla", o.cla, "the classification file to use (default: see read_dataset.h)")->type_name("FILE");
  app.add_option("--methods", methods,
                 "comma-separated, among: " BOF_BENCHMARK_METHOD_LIST " (default: bof), and their variants: "
                 "bof:KEY=V[:KEY=V...] and bof-paper:... (keys of Bof_configuration::apply_overrides, "
                 "doc/retrieval.md), icc:matching=|penalty=|mode=, hks-bof:hscale=R (time-scale search up to R):htol=G "
                 "(doc/baselines.md)")
      ->type_name("LIST");
  app.add_option("--threads", o.threads, "threads (default 0: all cores); results do not depend on it")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o.seed, "seed of every random choice (default: 0)")->type_name("S");
  app.add_option("--target-vertices", o.target_vertices,
                 "simplify every mesh to about N vertices after stage 0 (edge collapse, Lindstrom-Turk; "
                 "default 0: the meshes as read; N >= 100)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", o.out, "output folder (default: bof_results)")->type_name("DIR");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  app.add_flag("--resume", o.resume,
               "reuse what an earlier (e.g. interrupted) run with the same cache wrote: eigenbases, curves and "
               "distance matrices; only what is missing or corrupt is computed, and the results are identical to "
               "an uninterrupted run");
  app.add_option("--cache", o.cache, "the run cache, written as the run goes (default: OUT/cache)")->type_name("DIR");
  bool no_cache = false;
  app.add_flag("--no-cache", no_cache, "write no cache (a run then cannot be resumed)");
  app.add_option("--partial", partial,
                 "also score partial queries: every model with the fraction F of its area removed, against the "
                 "complete models (its own original excluded); per query its nearest model in "
                 "OUT/queries_<mode>_<F>.tsv")
      ->type_name("F[,F...]");
  app.add_option("--partial-mode", o.partial_mode,
                 "how the part is removed: ball (around a feature point, default), plane, grow")
      ->type_name("M")
      ->check(CLI::IsMember({"ball", "plane", "grow"}));
  app.add_flag("--fill-holes", o.fill_holes,
               "with --partial: the spectral descriptors of a partial query (shapedna, hks-bof, the HKS half of "
               "bof) on its cut closed by a faired patch (fill_holes()), its curves on the cut mesh; the mode is "
               "then reported as <mode>-filled");
  app.add_flag("--combined", o.combined,
               "also score combined queries (two models of different classes joined): the rank of the first "
               "model of each class and the first 5 results; combined.svg shows the first 5 queries and their "
               "first 5 results by the first method");
  app.add_option("--held-out", o.held_out,
                 "also score complete models never seen by the index: K stratified folds, each queried "
                 "against the index methods (bof, bof-paper and their vector-form variants, hks-bof, shapedna) "
                 "trained on the other folds")
      ->type_name("K")
      ->check(CLI::Range(2, 1000));
  // Tests of --resume: exit (status 3) after N cache entries. Not listed in the help.
  app.add_option("--simulate-interrupt", o.simulate_interrupt)->group("");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::CallForHelp&)
  {
    std::cout << app.help();
    std::exit(0);
  }
  catch(const CLI::ParseError& e)
  {
    fail_usage(e.what());
  }
  o.use_cache = !no_cache;
  o.methods = split_list(methods);
  for(const std::string& f : split_list(partial))
  {
    try
    {
      std::size_t pos = 0;
      const double x = std::stod(f, &pos);
      if(pos != f.size() || !(x > 0 && x <= 0.9)) throw std::invalid_argument(f);
      o.partial_fractions.push_back(x);
    }
    catch(const std::exception&)
    {
      fail_usage("--partial expects fractions in (0, 0.9], got '" + f + "'");
    }
  }
  if(o.methods.empty()) fail_usage("--methods is empty");
  if(o.fill_holes && o.partial_fractions.empty()) fail_usage("--fill-holes needs --partial");
  if(o.held_out && std::none_of(o.methods.begin(), o.methods.end(), has_vector_form))
    fail_usage("--held-out needs a method of the index among --methods (bof, bof-paper, hks-bof, shapedna)");
  if(o.resume && !o.use_cache) fail_usage("--resume needs the cache: do not combine it with --no-cache");
  for(const std::string& m : o.methods)
    if(const std::string e = method_error(m); !e.empty()) fail_usage(e);
  if(o.threads == 0) o.threads = CGAL_bof::internal::resolve_threads(0);
  return o;
}

std::string fixed(double x, int digits = 3)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

// JSON is written with nlohmann-json: strings are escaped by it (control characters as \uXXXX,
// invalid UTF-8 replaced by U+FFFD, see write_json()), non-finite numbers become null.
typedef nlohmann::ordered_json Json;

Json json_number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json psb_json(const CGAL_bof::Retrieval_measures& m)
{
  return Json{{"nn", json_number(m.nn)}, {"ft", json_number(m.ft)}, {"st", json_number(m.st)},
              {"e", json_number(m.e)}, {"dcg", json_number(m.dcg)}};
}

Json paper_json(const CGAL_bof::Retrieval_measures& m)
{
  return Json{{"nn", json_number(m.nn)}, {"ft", json_number(m.ft)}, {"st", json_number(m.st)}, {"e", json_number(m.e)}};
}

void write_json(const fs::path& file, const Json& j)
{
  std::ofstream f(file);
  f << j.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
  if(!f) throw CGAL_bof::Invalid_input(file.string(), "cannot write the file");
}

double peak_rss_mb()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

struct Evaluated_method
{
  std::string name;
  Method_output output;
  CGAL_bof::Retrieval_scores psb, paper;
};

// The paper-style table (Table 1): all classes, then per class; NN FT ST E (+ DCG for PSB).
std::string results_table(const std::vector<Evaluated_method>& methods, const std::vector<std::string>& class_names,
                          bool paper, bool markdown)
{
  std::ostringstream s;
  const char* sep = markdown ? " | " : "  ";
  auto row = [&](const std::string& label, const CGAL_bof::Retrieval_measures& m) {
    if(markdown) s << "| ";
    s << std::left << std::setw(markdown ? 0 : 34) << label << sep << fixed(m.nn) << sep << fixed(m.ft) << sep << fixed(m.st)
      << sep << fixed(m.e);
    if(!paper) s << sep << fixed(m.dcg);
    s << (markdown ? " |\n" : "\n");
  };
  if(markdown)
    s << (paper ? "| class (method) | NN | FT | ST | E |\n|---|---|---|---|---|\n"
                : "| class (method) | NN | FT | ST | E | DCG |\n|---|---|---|---|---|---|\n");
  else
    s << std::left << std::setw(34) << "class (method)" << "  NN     FT     ST     E" << (paper ? "" : "      DCG") << "\n";
  for(const auto& m : methods) row("All classes (" + m.name + ")", paper ? m.paper.micro() : m.psb.micro());
  for(std::size_t c = 0; c < class_names.size(); ++c)
    for(const auto& m : methods)
    {
      const auto& sc = paper ? m.paper : m.psb;
      for(const auto& pc : sc.per_class)
        if(pc.name == class_names[c]) row(pc.name + " (" + m.name + ")", pc.scores);
    }
  return s.str();
}

} // namespace

int main(int argc, char** argv)
{
  const auto t_start = std::chrono::steady_clock::now();
  Options opt = parse(argc, argv);
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if(ec || !fs::is_directory(opt.out))
  {
    std::cerr << "bof_benchmark: cannot create the output folder '" << opt.out << "'\n";
    return 1;
  }

  // ---------------------------------------------------------------- the dataset
  CGAL_bof::Dataset dataset;
  try
  {
    if(opt.dataset.empty())
    {
      const std::string dir = (fs::path(opt.out) / "synthetic").string();
      CGAL_bof::Synthetic_dataset_options so;
      so.seed = opt.seed + 1;
      so.number_of_threads = static_cast<unsigned>(opt.threads);
      Progress progress("synthetic dataset", 0, opt.quiet);
      so.progress = [&progress](std::size_t done, std::size_t total, const std::string&) { progress.set(done, total); };
      const auto syn = CGAL_bof::make_synthetic_dataset(dir, so);
      progress.finish();
      opt.dataset = dir;
      if(opt.cla.empty()) opt.cla = syn.cla_file;
    }
    dataset = CGAL_bof::read_dataset(opt.dataset, opt.cla);
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_benchmark: " << e.what() << "\n";
    return 1;
  }
  if(!opt.quiet)
    std::cerr << "dataset " << dataset.name << ": " << dataset.number_of_models() << " models, "
              << dataset.number_of_classes() << " classes (" << dataset.classification_file << "); methods:";
  for(const auto& m : opt.methods) if(!opt.quiet) std::cerr << ' ' << m;
  if(!opt.quiet) std::cerr << "; " << opt.threads << " threads\n";

  // ---------------------------------------------------------------- the run cache
  std::unique_ptr<Run_cache> cache;
  try
  {
    if(opt.use_cache)
      cache = std::make_unique<Run_cache>(opt.cache.empty() ? (fs::path(opt.out) / "cache").string() : opt.cache, opt.resume,
                                          opt.simulate_interrupt, "/proc/self/exe");
    else
      cache = std::make_unique<Run_cache>();
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_benchmark: " << e.what() << "\n";
    return 1;
  }

  // ---------------------------------------------------------------- per-model stages
  Collection collection;
  Stage_seconds stage_seconds;
  try
  {
    collection = describe_models(dataset, opt, stage_seconds, *cache);
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_benchmark: " << e.what() << "\n";
    return 1;
  }
  std::vector<std::size_t> ok = collection.good_models();
  for(const Model_data& m : collection.models)
    if(!m.ok) std::cerr << "skipped " << m.name << " (" << m.mesh_file << "): " << m.error << "\n";
  if(ok.size() < 2)
  {
    std::cerr << "bof_benchmark: fewer than two usable models; nothing to evaluate\n";
    return 1;
  }
  std::vector<std::string> labels;
  for(std::size_t i : ok) labels.push_back(dataset.class_names[collection.models[i].class_index]);

  // ---------------------------------------------------------------- methods
  std::vector<Evaluated_method> evaluated;
  Trained_methods trained;                     // the index methods trained on the database
  CGAL_bof::Bof_shared_work& shared = trained.work; // one tangent embedding of the database for all
  for(const std::string& name : opt.methods)
  {
    Evaluated_method em;
    em.name = name;
    try
    {
      em.output = run_method_cached(name, collection, ok, opt, shared, trained, *cache, ok.size());
      em.psb = CGAL_bof::evaluate_retrieval(em.output.distances, labels);
      em.paper = CGAL_bof::evaluate_retrieval(em.output.distances, labels, CGAL_bof::parameters::include_query(true));
      CGAL_bof::write_psb_matrix((fs::path(opt.out) / (name + ".matrix")).string(), em.output.distances);
    }
    catch(const std::exception& e)
    {
      std::cerr << "bof_benchmark: method " << name << " failed: " << e.what() << "\n";
      return 1;
    }
    evaluated.push_back(std::move(em));
  }
  if(ok.size() != collection.models.size())
  {
    // The matrices cover the evaluated models only: write their classification for psbTable.
    CGAL_bof::Classification cls;
    for(std::size_t c = 0; c < dataset.number_of_classes(); ++c)
    {
      std::vector<std::string> ids;
      for(std::size_t i : ok)
        if(collection.models[i].class_index == c) ids.push_back(dataset.models[i].id);
      if(!ids.empty()) cls.add_class(dataset.class_names[c], ids);
    }
    CGAL_bof::write_cla((fs::path(opt.out) / "evaluated.cla").string(), cls);
  }

  // ---------------------------------------------------------------- partial and combined queries
  struct Query_run
  {
    std::string mode;
    double fraction = 0;
    Query_set set;
    std::vector<Query_method_result> results;
  };
  std::vector<Query_run> query_runs;
  try
  {
    for(double f : opt.partial_fractions)
    {
      Query_run run;
      run.mode = opt.partial_mode + (opt.fill_holes ? "-filled" : "");
      run.fraction = f;
      run.set = make_partial_queries(collection, ok, CGAL_bof::partial_mode_from_name(opt.partial_mode), f, opt, *cache);
      run.results = evaluate_queries(collection, ok, run.set, dataset.class_names, opt, trained, *cache);
      query_runs.push_back(std::move(run));
    }
    if(opt.combined)
    {
      Query_run run;
      run.mode = "combined";
      run.set = make_combined_queries(collection, ok, dataset.number_of_classes(), opt, *cache);
      run.results = evaluate_queries(collection, ok, run.set, dataset.class_names, opt, trained, *cache);
      query_runs.push_back(std::move(run));
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_benchmark: partial or combined queries failed: " << e.what() << "\n";
    return 1;
  }
  std::vector<Held_out_result> held_out;
  if(opt.held_out)
    try
    {
      held_out = evaluate_held_out(collection, ok, labels, opt.held_out, opt);
    }
    catch(const std::exception& e)
    {
      std::cerr << "bof_benchmark: held-out queries failed: " << e.what() << "\n";
      return 1;
    }
  for(const Query_run& run : query_runs)
    for(const Model_data& m : run.set.queries.models)
      if(!m.ok) std::cerr << "skipped query " << m.name << " (" << run.set.label << "): " << m.error << "\n";
  auto usable_queries = [](const Query_run& run) {
    std::size_t n = 0;
    for(const Model_data& m : run.set.queries.models) n += m.ok ? 1 : 0;
    return n;
  };
  std::string query_table;
  {
    std::ostringstream t;
    for(const Query_run& run : query_runs)
    {
      if(run.mode == "combined")
      {
        t << "\n## Combined queries: rank of the first model of each class (1 = first result)\n\n| query | classes |";
        for(const auto& r : run.results) t << ' ' << r.method << " |";
        t << "\n|---|---|";
        for(std::size_t k = 0; k < run.results.size(); ++k) t << "---|";
        t << "\n";
        std::size_t j = 0;
        for(std::size_t k = 0; k < run.set.queries.models.size(); ++k)
        {
          const Model_data& m = run.set.queries.models[k];
          if(!m.ok) continue;
          t << "| " << m.name << " | " << dataset.class_names[collection.models[ok[run.set.original[k]]].class_index] << " + "
            << dataset.class_names[collection.models[ok[run.set.second[k]]].class_index] << " |";
          for(const auto& r : run.results) t << ' ' << r.combined_ranks[j].first << ", " << r.combined_ranks[j].second << " |";
          t << "\n";
          ++j;
        }
        if(!run.results.empty())
        {
          const Query_method_result& r = run.results.front();
          t << "\nFirst 5 results by " << r.method << ":\n\n";
          j = 0;
          for(std::size_t k = 0; k < run.set.queries.models.size(); ++k)
          {
            if(!run.set.queries.models[k].ok) continue;
            t << "- " << run.set.queries.models[k].name << ":";
            for(std::size_t pos = 0; pos < r.combined_top[j].size(); ++pos)
            {
              const Model_data& m = collection.models[ok[r.combined_top[j][pos]]];
              t << (pos ? ", " : " ") << m.name << " (" << dataset.class_names[m.class_index] << ")";
            }
            t << "\n";
            ++j;
          }
        }
        continue;
      }
      t << "\n## Partial queries: " << run.set.label << " (removed " << fixed(run.set.mean_removed_fraction) << " of the area on average; "
        << usable_queries(run) << " of " << run.set.queries.models.size() << " queries usable)\n\n"
        << "| method | protocol | NN | FT | ST | E | DCG | NN (paper) | FT (paper) |\n|---|---|---|---|---|---|---|---|---|\n";
      for(const auto& r : run.results)
        t << "| " << r.method << " | " << (r.out_of_sample ? "out-of-sample" : "transductive") << " | " << fixed(r.psb.nn) << " | " << fixed(r.psb.ft) << " | " << fixed(r.psb.st) << " | "
          << fixed(r.psb.e) << " | " << fixed(r.psb.dcg) << " | " << fixed(r.paper.nn) << " | " << fixed(r.paper.ft) << " |\n";
    }
    if(!held_out.empty())
    {
      t << "\n## Complete models never seen: " << opt.held_out << " stratified folds, each queried against the others "
        << "(index methods only; in-sample scores of the same run beside them)\n\n"
        << "| method | NN | FT | ST | E | DCG | in-sample NN | in-sample FT | NN (paper) | FT (paper) |\n"
        << "|---|---|---|---|---|---|---|---|---|---|\n";
      for(const Held_out_result& r : held_out)
      {
        const auto in = std::find_if(evaluated.begin(), evaluated.end(), [&](const Evaluated_method& e) { return e.name == r.method; });
        const CGAL_bof::Retrieval_measures& m = r.scores.psb;
        t << "| " << r.method << " | " << fixed(m.nn) << " | " << fixed(m.ft) << " | " << fixed(m.st) << " | " << fixed(m.e)
          << " | " << fixed(m.dcg) << " | " << fixed(in->psb.nn) << " | " << fixed(in->psb.ft) << " | "
          << fixed(r.scores.paper.nn) << " | " << fixed(r.scores.paper.ft) << " |\n";
      }
    }
    query_table = t.str();
  }
  if(!opt.partial_fractions.empty())
  {
    std::map<std::string, std::vector<std::pair<double, double>>> curves;
    std::vector<double> fractions = {0.0};
    for(const auto& em : evaluated) curves[em.name].emplace_back(em.psb.nn, em.psb.ft);
    for(const Query_run& run : query_runs)
      if(run.mode != "combined")
      {
        fractions.push_back(run.fraction);
        for(const auto& r : run.results) curves[r.method].emplace_back(r.psb.nn, r.psb.ft);
      }
    write_partial_svg((fs::path(opt.out) / "partial.svg").string(),
                      "Partial queries (" + opt.partial_mode + (opt.fill_holes ? ", holes filled" : "") + "), " + dataset.name, fractions, opt.methods, curves);
  }
  for(const Query_run& run : query_runs)
    if(run.mode == "combined" && !run.results.empty())
    {
      try
      {
        write_combined_svg((fs::path(opt.out) / "combined.svg").string(),
                           "Combined queries, " + dataset.name + ": the query and its first 5 results by " + run.results.front().method,
                           collection, ok, run.set, run.results.front(), dataset.class_names);
      }
      catch(const std::exception& e)
      {
        std::cerr << "bof_benchmark: combined.svg not written: " << e.what() << "\n";
      }
    }

  // ---------------------------------------------------------------- what the cache did
  const std::vector<std::string> bad_entries = cache->bad_entries();
  for(const std::string& b : bad_entries) std::cerr << "cache entry " << b << ": recomputed\n";
  for(const std::string& f : cache->unwritable_entries()) std::cerr << "bof_benchmark: could not write the cache entry " << f << "\n";
  if(cache->resuming() && !opt.quiet)
    std::cerr << "resumed from " << cache->directory() << ": eigenbases " << cache->eigenbases_loaded << " read, "
              << cache->eigenbases_computed << " computed; curves " << cache->curves_loaded << " read, " << cache->curves_computed
              << " computed; methods " << cache->methods_loaded << " read, " << cache->methods_computed << " computed; "
              << bad_entries.size() << " corrupt or stale entries\n";

  // ---------------------------------------------------------------- outputs
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::vector<std::string> present_classes;
  for(std::size_t c = 0; c < dataset.number_of_classes(); ++c)
    for(std::size_t i : ok)
      if(collection.models[i].class_index == c) { present_classes.push_back(dataset.class_names[c]); break; }
  {
    Json js;
    js["dataset"] = dataset.name;
    js["models"] = ok.size();
    js["classes"] = present_classes.size();
    js["threads"] = opt.threads;
    js["seed"] = opt.seed;
    js["target_vertices"] = opt.target_vertices;
    js["classification"] = dataset.classification_file;
    js["skipped"] = Json::array();
    for(const Model_data& m : collection.models)
      if(!m.ok) js["skipped"].push_back(Json{{"model", m.name}, {"file", m.mesh_file}, {"reason", m.error}});
    Json& methods = js["methods"] = Json::object();
    for(const auto& em : evaluated)
    {
      Json jm;
      jm["psb"] = psb_json(em.psb.micro());
      jm["paper"] = paper_json(em.paper.micro());
      jm["per_class"] = Json::object();
      for(const auto& pc : em.psb.per_class)
      {
        const CGAL_bof::Class_retrieval_scores* pp = nullptr;
        for(const auto& q : em.paper.per_class)
          if(q.name == pc.name) pp = &q;
        jm["per_class"][pc.name] = Json{{"psb", psb_json(pc.scores)},
                                        {"paper", paper_json(pp ? pp->scores : CGAL_bof::Retrieval_measures())}};
      }
      jm["seconds"] = Json{{"descriptors", json_number(em.output.seconds.descriptors)},
                           {"vocabulary", json_number(em.output.seconds.vocabulary)},
                           {"matching", json_number(em.output.seconds.matching)}};
      if(!em.output.notes.empty()) jm["configuration"] = em.output.notes;
      methods[em.name] = jm;
    }
    for(const Query_run& run : query_runs)
    {
      if(run.mode == "combined") continue;
      Json jr;
      jr["queries"] = usable_queries(run);
      jr["skipped"] = run.set.queries.models.size() - usable_queries(run);
      jr["removed_fraction"] = json_number(run.set.mean_removed_fraction);
      if(opt.fill_holes)
      {
        CGAL_bof::Hole_filling_report sum;
        for(const Model_data& q : run.set.queries.models)
        {
          sum.holes_found += q.hole_filling.holes_found;
          sum.holes_filled += q.hole_filling.holes_filled;
          sum.holes_left_open += q.hole_filling.holes_left_open;
          sum.fairing_failures += q.hole_filling.fairing_failures;
        }
        jr["holes"] = Json{{"found", sum.holes_found}, {"filled", sum.holes_filled},
                           {"left_open", sum.holes_left_open}, {"not_faired", sum.fairing_failures}};
      }
      jr["methods"] = Json::object();
      for(const auto& r : run.results)
        jr["methods"][r.method] =
            Json{{"protocol", r.out_of_sample ? "out-of-sample" : "transductive"}, {"psb", psb_json(r.psb.micro())},
                 {"paper", paper_json(r.paper.micro())}, {"seconds", json_number(r.seconds)}};
      js["partial"][run.mode][fixed(run.fraction, 2)] = jr;
    }
    for(const Query_run& run : query_runs)
    {
      if(run.mode != "combined") continue;
      Json& combined = js["combined"] = Json::array();
      std::size_t j = 0;
      for(std::size_t k = 0; k < run.set.queries.models.size(); ++k)
      {
        const Model_data& m = run.set.queries.models[k];
        if(!m.ok) continue;
        Json q;
        q["query"] = m.name;
        q["classes"] = Json::array({dataset.class_names[collection.models[ok[run.set.original[k]]].class_index],
                                    dataset.class_names[collection.models[ok[run.set.second[k]]].class_index]});
        for(const auto& r : run.results)
          q["first_rank"][r.method] = Json::array({r.combined_ranks[j].first, r.combined_ranks[j].second});
        for(const auto& r : run.results)
        {
          Json top = Json::array();
          for(std::size_t t : r.combined_top[j])
          {
            const Model_data& tm = collection.models[ok[t]];
            top.push_back(Json{{"model", tm.name}, {"class", dataset.class_names[tm.class_index]}});
          }
          q["top5"][r.method] = top;
        }
        combined.push_back(q);
        ++j;
      }
    }
    if(!held_out.empty())
    {
      Json& h = js["held_out"];
      h["folds"] = opt.held_out;
      for(const Held_out_result& r : held_out)
        h["methods"][r.method] = Json{{"psb", psb_json(r.scores.psb)}, {"paper", paper_json(r.scores.paper)},
                                      {"queries", r.scores.psb_queries}, {"seconds", json_number(r.seconds)}};
    }
    js["seconds"] = Json{{"preparation", json_number(stage_seconds.preparation)},
                         {"eigenbasis", json_number(stage_seconds.eigenbasis)},
                         {"curves", json_number(stage_seconds.curves)},
                         {"total", json_number(total)}};
    js["curves_per_model"] = collection.curve_statistics_json();
    js["cache"] = Json{{"directory", cache->enabled() ? Json(cache->directory()) : Json(nullptr)},
                       {"resumed", cache->resuming()},
                       {"eigenbases_read", cache->eigenbases_loaded.load()},
                       {"eigenbases_computed", cache->eigenbases_computed.load()},
                       {"curves_read", cache->curves_loaded.load()},
                       {"curves_computed", cache->curves_computed.load()},
                       {"methods_read", cache->methods_loaded.load()},
                       {"methods_computed", cache->methods_computed.load()},
                       {"corrupt_entries", bad_entries.size()}};
    js["peak_rss_mb"] = std::round(peak_rss_mb());
    write_json(fs::path(opt.out) / "results.json", js);
  }
  {
    std::vector<std::pair<std::string, CGAL_bof::Precision_recall_curve>> curves;
    for(const auto& em : evaluated) curves.emplace_back(em.name, em.psb.pr_curve);
    CGAL_bof::write_pr_curves_csv((fs::path(opt.out) / "pr_curves.csv").string(), curves);
    CGAL_bof::write_pr_curves_svg((fs::path(opt.out) / "pr_curves.svg").string(), curves,
                                  "Precision-recall, " + dataset.name + " (" + std::to_string(ok.size()) + " models)");
  }
  const std::string paper_table = results_table(evaluated, present_classes, true, false);
  const std::string psb_table = results_table(evaluated, present_classes, false, false);
  {
    std::ofstream md(fs::path(opt.out) / "table.md");
    md << "# " << dataset.name << ": " << ok.size() << " models, " << present_classes.size() << " classes\n\n";
    md << "## Paper convention (query counted at rank 1 for FT/ST/E, E over the first 10)\n\n"
       << results_table(evaluated, present_classes, true, true);
    md << "\n## PSB convention (psbTable: query excluded, E over the first 32, DCG)\n\n"
       << results_table(evaluated, present_classes, false, true);
    md << "\nTimes (s): preparation " << fixed(stage_seconds.preparation, 2) << ", eigenbasis "
       << fixed(stage_seconds.eigenbasis, 2) << ", curves " << fixed(stage_seconds.curves, 2) << ", total "
       << fixed(total, 2) << " (" << opt.threads << " threads); peak memory " << fixed(peak_rss_mb(), 0) << " MB\n";
    md << query_table;
  }
  std::cout << dataset.name << ": " << ok.size() << " models, " << present_classes.size() << " classes"
            << (ok.size() != collection.models.size() ? " (" + std::to_string(collection.models.size() - ok.size()) + " skipped)" : "")
            << "\n\nPaper convention (as in the paper's Table 1)\n" << paper_table << "\nPSB convention (psbTable)\n"
            << psb_table << query_table << "\nTotal " << fixed(total, 1) << " s, peak memory " << fixed(peak_rss_mb(), 0)
            << " MB; results in " << opt.out << "/\n";
  return 0;
}
