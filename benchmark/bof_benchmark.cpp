// bof_benchmark: the SHREC-style retrieval benchmark of CGAL_bof (DESIGN.md §5).
//
//   bof_benchmark [--dataset DIR] [--cla FILE] [--methods bof,bof-paper,icc,shapedna,hks-bof]
//                 [--threads N] [--seed S] [--out DIR] [--quiet] [--resume] [--cache DIR]
//                 [--no-cache] [--partial F,...] [--partial-mode M] [--fill-holes] [--combined]
//
// Per model (one model per thread): stage 0 (read + prepare), stage 1 (eigenbasis, computed once
// and shared by every method), stages 2-4 (closed curves, when a curve method is asked for).
// Per method: descriptors, vocabulary (if any), distance matrix, then the scores under the PSB
// convention and the paper's convention. Outputs in --out: results.json, table.md,
// <method>.matrix (PSB binary, rows in .cla order), pr_curves.csv, pr_curves.svg; with --partial
// partial.svg and queries_<mode>_<fraction>.tsv, with --combined combined.svg. What is computed (eigenbases, curves, the matrices
// of the methods) is written to the run cache as it goes (bof_benchmark_cache.h); --resume reads
// it back, so an interrupted run recomputes only what is missing (and any corrupt entry).
#include "bof_benchmark_partial.h"

#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_pr_curves_svg.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Retrieval/psb_matrix.h>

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

const char* usage =
    "usage: bof_benchmark [--dataset DIR] [--cla FILE] [--methods LIST] [--threads N] [--seed S]\n"
    "                     [--out DIR] [--quiet] [--resume] [--cache DIR] [--no-cache]\n"
    "                     [--partial F,...] [--partial-mode M] [--fill-holes] [--combined]\n"
    "  --dataset DIR   a dataset folder: meshes/ + a .cla or classes.csv (default: generate the\n"
    "                  synthetic default dataset into OUT/synthetic and run on it)\n"
    "  --cla FILE      the classification file to use (default: see DESIGN.md / read_dataset.h)\n"
    "  --methods LIST  comma-separated, among: " BOF_BENCHMARK_METHOD_LIST " (default: bof), and their\n"
    "                  variants: bof:KEY=V[:KEY=V...] and bof-paper:... (keys of\n"
    "                  Bof_configuration::apply_overrides, doc/retrieval.md), icc:matching=|penalty=|mode=,\n"
    "                  hks-bof:hscale=R (time-scale search up to R):htol=G (doc/baselines.md)\n"
    "  --threads N     worker threads (default: all cores); results do not depend on it\n"
    "  --seed S        seed of every random choice (default: 0)\n"
    "  --out DIR       output folder (default: bof_results)\n"
    "  --quiet         no progress on stderr\n"
    "  --resume        reuse what an earlier (e.g. interrupted) run with the same cache wrote:\n"
    "                  eigenbases, curves and distance matrices; only what is missing or corrupt\n"
    "                  is computed, and the results are identical to an uninterrupted run\n"
    "  --cache DIR     the run cache, written as the run goes (default: OUT/cache)\n"
    "  --no-cache      write no cache (a run then cannot be resumed)\n"
    "  --partial F[,F...]  also score partial queries: every model with the fraction F of its area\n"
    "                  removed, against the complete models (its own original excluded); per query\n"
    "                  its nearest model in OUT/queries_<mode>_<F>.tsv\n"
    "  --partial-mode M  how the part is removed: ball (around a feature point, default), plane, grow\n"
    "  --fill-holes    with --partial: the spectral descriptors of a partial query (shapedna, hks-bof,\n"
    "                  the HKS half of bof) on its cut closed by a faired patch (fill_holes()), its\n"
    "                  curves on the cut mesh; the mode is then reported as <mode>-filled\n"
    "  --combined      also score combined queries (two models of different classes joined): the rank\n"
    "                  of the first model of each class and the first 5 results; combined.svg shows\n"
    "                  the first 5 queries and their first 5 results by the first method\n";

[[noreturn]] void fail_usage(const std::string& message)
{
  std::cerr << "bof_benchmark: " << message << "\n" << usage;
  std::exit(2);
}

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if(i + 1 >= argc) fail_usage(std::string(name) + " needs a value");
      return argv[++i];
    };
    auto number = [&](const char* name) -> long long {
      const std::string v = value(name);
      try
      {
        std::size_t pos = 0;
        const long long x = std::stoll(v, &pos);
        if(pos != v.size() || x < 0) throw std::invalid_argument(v);
        return x;
      }
      catch(const std::exception&)
      {
        fail_usage(std::string(name) + " expects a non-negative integer, got '" + v + "'");
      }
    };
    if(a == "--dataset") o.dataset = value("--dataset");
    else if(a == "--cla") o.cla = value("--cla");
    else if(a == "--methods") o.methods = split_list(value("--methods"));
    else if(a == "--threads") o.threads = static_cast<std::size_t>(number("--threads"));
    else if(a == "--seed") o.seed = static_cast<std::uint64_t>(number("--seed"));
    else if(a == "--out") o.out = value("--out");
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--combined") o.combined = true;
    else if(a == "--fill-holes") o.fill_holes = true;
    else if(a == "--resume") o.resume = true;
    else if(a == "--no-cache") o.use_cache = false;
    else if(a == "--cache") o.cache = value("--cache");
    else if(a == "--simulate-interrupt") // tests of --resume: exit (status 3) after N cache entries
      o.simulate_interrupt = static_cast<std::size_t>(number("--simulate-interrupt"));
    else if(a == "--partial-mode")
    {
      o.partial_mode = value("--partial-mode");
      if(o.partial_mode != "ball" && o.partial_mode != "plane" && o.partial_mode != "grow")
        fail_usage("--partial-mode expects ball, plane or grow, got '" + o.partial_mode + "'");
    }
    else if(a == "--partial")
    {
      for(const std::string& f : split_list(value("--partial")))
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
    }
    else if(a == "--help" || a == "-h") { std::cout << usage; std::exit(0); }
    else fail_usage("unknown argument '" + a + "'");
  }
  if(o.methods.empty()) fail_usage("--methods is empty");
  if(o.fill_holes && o.partial_fractions.empty()) fail_usage("--fill-holes needs --partial");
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

std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\') { out += '\\'; out += c; }
    else if(c == '\n') out += "\\n";
    else if(static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string psb_json(const CGAL_bof::Retrieval_measures& m)
{
  return "{\"nn\": " + json_number(m.nn) + ", \"ft\": " + json_number(m.ft) + ", \"st\": " + json_number(m.st) +
         ", \"e\": " + json_number(m.e) + ", \"dcg\": " + json_number(m.dcg) + "}";
}

std::string paper_json(const CGAL_bof::Retrieval_measures& m)
{
  return "{\"nn\": " + json_number(m.nn) + ", \"ft\": " + json_number(m.ft) + ", \"st\": " + json_number(m.st) +
         ", \"e\": " + json_number(m.e) + "}";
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
  CGAL_bof::Bof_shared_work shared;
  for(const std::string& name : opt.methods)
  {
    Evaluated_method em;
    em.name = name;
    try
    {
      em.output = run_method_cached(name, collection, ok, opt, shared, *cache);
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
      run.results = evaluate_queries(collection, ok, run.set, dataset.class_names, opt, *cache);
      query_runs.push_back(std::move(run));
    }
    if(opt.combined)
    {
      Query_run run;
      run.mode = "combined";
      run.set = make_combined_queries(collection, ok, dataset.number_of_classes(), opt, *cache);
      run.results = evaluate_queries(collection, ok, run.set, dataset.class_names, opt, *cache);
      query_runs.push_back(std::move(run));
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof_benchmark: partial or combined queries failed: " << e.what() << "\n";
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
        << "| method | NN | FT | ST | E | DCG | NN (paper) | FT (paper) |\n|---|---|---|---|---|---|---|---|\n";
      for(const auto& r : run.results)
        t << "| " << r.method << " | " << fixed(r.psb.nn) << " | " << fixed(r.psb.ft) << " | " << fixed(r.psb.st) << " | "
          << fixed(r.psb.e) << " | " << fixed(r.psb.dcg) << " | " << fixed(r.paper.nn) << " | " << fixed(r.paper.ft) << " |\n";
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
    std::ostringstream js;
    js << "{\n  \"dataset\": " << json_string(dataset.name) << ", \"models\": " << ok.size()
       << ", \"classes\": " << present_classes.size() << ", \"threads\": " << opt.threads << ", \"seed\": " << opt.seed
       << ",\n  \"classification\": " << json_string(dataset.classification_file)
       << ",\n  \"skipped\": [";
    bool first = true;
    for(const Model_data& m : collection.models)
      if(!m.ok)
      {
        js << (first ? "" : ", ") << "{\"model\": " << json_string(m.name) << ", \"file\": " << json_string(m.mesh_file)
           << ", \"reason\": " << json_string(m.error) << "}";
        first = false;
      }
    js << "],\n  \"methods\": {\n";
    for(std::size_t k = 0; k < evaluated.size(); ++k)
    {
      const auto& em = evaluated[k];
      js << "    " << json_string(em.name) << ": {\n      \"psb\": " << psb_json(em.psb.micro())
         << ",\n      \"paper\": " << paper_json(em.paper.micro()) << ",\n      \"per_class\": {";
      for(std::size_t c = 0; c < em.psb.per_class.size(); ++c)
      {
        const auto& pc = em.psb.per_class[c];
        const CGAL_bof::Class_retrieval_scores* pp = nullptr;
        for(const auto& q : em.paper.per_class)
          if(q.name == pc.name) pp = &q;
        js << (c ? ", " : "") << "\n        " << json_string(pc.name) << ": {\"psb\": " << psb_json(pc.scores)
           << ", \"paper\": " << paper_json(pp ? pp->scores : CGAL_bof::Retrieval_measures()) << "}";
      }
      js << "},\n      \"seconds\": {\"descriptors\": " << json_number(em.output.seconds.descriptors)
         << ", \"vocabulary\": " << json_number(em.output.seconds.vocabulary)
         << ", \"matching\": " << json_number(em.output.seconds.matching) << "}";
      if(!em.output.notes.empty()) js << ",\n      \"configuration\": " << json_string(em.output.notes);
      js << "\n    }" << (k + 1 < evaluated.size() ? "," : "") << "\n";
    }
    js << "  },\n";
    bool any_partial = false, first_mode = true;
    for(const Query_run& run : query_runs) any_partial = any_partial || run.mode != "combined";
    if(any_partial)
    {
      js << "  \"partial\": {";
      std::vector<std::string> modes;
      for(const Query_run& run : query_runs)
        if(run.mode != "combined" && std::find(modes.begin(), modes.end(), run.mode) == modes.end()) modes.push_back(run.mode);
      for(const std::string& mode : modes)
      {
        js << (first_mode ? "" : ",") << "\n    " << json_string(mode) << ": {";
        first_mode = false;
        bool first_f = true;
        for(const Query_run& run : query_runs)
        {
          if(run.mode != mode) continue;
          js << (first_f ? "" : ",") << "\n      " << json_string(fixed(run.fraction, 2)) << ": {\"queries\": "
             << usable_queries(run) << ", \"skipped\": " << run.set.queries.models.size() - usable_queries(run)
             << ", \"removed_fraction\": " << json_number(run.set.mean_removed_fraction);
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
            js << ", \"holes\": {\"found\": " << sum.holes_found << ", \"filled\": " << sum.holes_filled
               << ", \"left_open\": " << sum.holes_left_open << ", \"not_faired\": " << sum.fairing_failures << "}";
          }
          js << ", \"methods\": {";
          first_f = false;
          for(std::size_t k = 0; k < run.results.size(); ++k)
            js << (k ? ", " : "") << "\n        " << json_string(run.results[k].method) << ": {\"psb\": "
               << psb_json(run.results[k].psb.micro()) << ", \"paper\": " << paper_json(run.results[k].paper.micro())
               << ", \"seconds\": " << json_number(run.results[k].seconds) << "}";
          js << "}}";
        }
        js << "}";
      }
      js << "},\n";
    }
    for(const Query_run& run : query_runs)
    {
      if(run.mode != "combined") continue;
      js << "  \"combined\": [";
      std::size_t j = 0;
      bool first_q = true;
      for(std::size_t k = 0; k < run.set.queries.models.size(); ++k)
      {
        const Model_data& m = run.set.queries.models[k];
        if(!m.ok) continue;
        js << (first_q ? "" : ",") << "\n    {\"query\": " << json_string(m.name) << ", \"classes\": ["
           << json_string(dataset.class_names[collection.models[ok[run.set.original[k]]].class_index]) << ", "
           << json_string(dataset.class_names[collection.models[ok[run.set.second[k]]].class_index]) << "], \"first_rank\": {";
        first_q = false;
        for(std::size_t r = 0; r < run.results.size(); ++r)
          js << (r ? ", " : "") << json_string(run.results[r].method) << ": [" << run.results[r].combined_ranks[j].first << ", "
             << run.results[r].combined_ranks[j].second << "]";
        js << "}, \"top5\": {";
        for(std::size_t r = 0; r < run.results.size(); ++r)
        {
          js << (r ? ", " : "") << json_string(run.results[r].method) << ": [";
          const auto& top = run.results[r].combined_top[j];
          for(std::size_t pos = 0; pos < top.size(); ++pos)
          {
            const Model_data& t = collection.models[ok[top[pos]]];
            js << (pos ? ", " : "") << "{\"model\": " << json_string(t.name) << ", \"class\": "
               << json_string(dataset.class_names[t.class_index]) << "}";
          }
          js << "]";
        }
        js << "}}";
        ++j;
      }
      js << "],\n";
    }
    js << "  \"seconds\": {\"preparation\": " << json_number(stage_seconds.preparation)
       << ", \"eigenbasis\": " << json_number(stage_seconds.eigenbasis) << ", \"curves\": " << json_number(stage_seconds.curves)
       << ", \"total\": " << json_number(total) << "},\n";
    js << "  \"curves_per_model\": " << collection.curve_statistics_json() << ",\n";
    js << "  \"cache\": {\"directory\": " << (cache->enabled() ? json_string(cache->directory()) : std::string("null"))
       << ", \"resumed\": " << (cache->resuming() ? "true" : "false") << ", \"eigenbases_read\": " << cache->eigenbases_loaded
       << ", \"eigenbases_computed\": " << cache->eigenbases_computed << ", \"curves_read\": " << cache->curves_loaded
       << ", \"curves_computed\": " << cache->curves_computed << ", \"methods_read\": " << cache->methods_loaded
       << ", \"methods_computed\": " << cache->methods_computed << ", \"corrupt_entries\": " << bad_entries.size() << "},\n";
    js << "  \"peak_rss_mb\": " << json_number(std::round(peak_rss_mb())) << "\n}\n";
    std::ofstream f(fs::path(opt.out) / "results.json");
    f << js.str();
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
