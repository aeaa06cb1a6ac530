// bof: the retrieval engine on the command line (DESIGN §7). Build an index of a folder of meshes
// once, keep it in a file, add models to it, query it with meshes it has never seen.
//
//   bof index DIR -o FILE [--methods M,...] [--labels FILE.cla] [--threads N] [--seed S] [--cache DIR]
//             [--train-sample N] [--target-vertices N] [--search auto|exact|hnsw]   (also: mpirun -n R bof index ...)
//   bof add FILE MESH... [--label L] [--cache DIR]
//   bof query FILE MESH... [-k 10] [--method M] [--search auto|exact|hnsw] [--json] [--svg OUT.svg --meshes DIR]
//   bof info FILE [--json]
//   bof describe MESH --out DIR
//
// Exit codes: 0 success; 1 an input could not be used (named on stderr; the others were
// processed); 2 usage error (also `--svg` without `--meshes`). A model whose mesh `bof query
// --svg` does not find in `--meshes DIR` (or cannot read) is a warning on stderr and an empty
// cell of the figure, not an error.
#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/build_shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Preparation/simplify_triangle_mesh.h>
#include <CGAL_bof/IO/internal/simplify_for_drawing.h>
#include <CGAL_bof/IO/write_mesh_svg_grid.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/internal/seconds_since.h>
#if CGAL_BOF_HAS_FAISS
#include <CGAL_bof/Index/Hnsw_search.h>
#endif
#if CGAL_BOF_HAS_MPI
#include <CGAL_bof/Index/Mpi_communicator.h>

#include <boost/mpi/environment.hpp>
#endif

#include <CGAL/IO/OFF.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

namespace {

struct Common
{
  std::size_t threads = 0;
  bool quiet = false;
  std::string cache; // folder of the description cache, empty for none
};

// Progress on stderr, at most once per second, and the last line always.
class Progress
{
public:
  Progress(const std::string& what, std::size_t total, bool quiet) : m_what(what), m_total(total), m_quiet(quiet) {}
  void step(const std::string& name)
  {
    const std::size_t done = ++m_done;
    if(m_quiet) return;
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto now = std::chrono::steady_clock::now();
    if(done == m_total || now - m_last > std::chrono::seconds(1))
    {
      m_last = now;
      std::cerr << m_what << " " << done << "/" << m_total << " (" << name << ")" << (done == m_total ? "\n" : "\r") << std::flush;
    }
  }

private:
  std::string m_what;
  std::size_t m_total;
  bool m_quiet;
  std::atomic<std::size_t> m_done{0};
  std::mutex m_mutex;
  std::chrono::steady_clock::time_point m_last;
};

std::vector<std::string> split_list(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ','))
    if(!item.empty()) out.push_back(item);
  return out;
}

// Which search: "exact", "hnsw" or "auto" (see the options of `bof index` and `bof query`).
constexpr std::size_t hnsw_threshold = 10000; // models from which `bof index --search auto` builds HNSW graphs

#if CGAL_BOF_HAS_FAISS
constexpr bool have_faiss = true;
#else
constexpr bool have_faiss = false;
#endif

void require_faiss(const std::string& what)
{
  if(!have_faiss)
    throw CGAL_bof::Invalid_input(what, "needs FAISS, and this bof was built without it (Debian libfaiss-dev, then configure again)");
}

// Builds (or extends) the HNSW graph of every method of `index` that should have one.
void update_search_structures(CGAL_bof::Shape_index& index, const std::string& search, bool quiet)
{
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    const bool has = !index.search_structure_kind(m).empty();
    const bool want = search == "hnsw" || (search == "auto" && (has || index.size() >= hnsw_threshold));
    if(!want)
    {
      if(search == "exact") index.set_search_structure(m, std::string(), std::string());
      continue;
    }
#if CGAL_BOF_HAS_FAISS
    const auto t0 = std::chrono::steady_clock::now();
    const CGAL_bof::Hnsw_search h = has ? CGAL_bof::Hnsw_search::from_index(index, m) : CGAL_bof::Hnsw_search::build(index, m);
    index.set_search_structure(m, CGAL_bof::Hnsw_search::kind, h.bytes());
    if(!quiet)
      std::cerr << "HNSW graph of " << index.encoder(m).specification() << ": " << h.size() << " models ("
                << std::fixed << std::setprecision(1) << CGAL_bof::internal::seconds_since(t0) << " s)" << std::endl;
#else
    if(search == "hnsw") require_faiss("--search hnsw");
    std::cerr << "bof: the HNSW graph of " << index.encoder(m).specification()
              << " is dropped (this bof was built without FAISS and cannot extend it)" << std::endl;
    index.set_search_structure(m, std::string(), std::string());
    (void)quiet;
#endif
  }
}

// The label of every file from a classification: a model id names the file whose stem is the id,
// or a prefix without digits followed by the id (the rule of read_dataset()).
std::vector<std::string> labels_of(const std::vector<std::string>& files, const std::string& cla, std::size_t& unlabelled)
{
  const CGAL_bof::Classification c = CGAL_bof::read_classification(cla);
  std::map<std::string, std::string> by_id;
  for(const auto& k : c.classes)
    for(const auto& id : k.models) by_id[id] = k.name;
  std::vector<std::string> out(files.size());
  unlabelled = 0;
  for(std::size_t i = 0; i < files.size(); ++i)
  {
    const std::string stem = fs::path(files[i]).stem().string();
    auto it = by_id.find(stem);
    if(it == by_id.end())
    {
      std::size_t p = 0;
      while(p < stem.size() && !std::isdigit(static_cast<unsigned char>(stem[p]))) ++p;
      if(p > 0 && p < stem.size()) it = by_id.find(stem.substr(p));
    }
    if(it != by_id.end()) out[i] = it->second;
    else ++unlabelled;
  }
  return out;
}

// Describes the files in parallel; a file that fails is reported on stderr and left out.
std::vector<CGAL_bof::Shape_description> describe_files(const std::vector<std::string>& files, const CGAL_bof::Description_options& how,
                                                        const Common& o, std::vector<std::size_t>& kept, std::size_t& failed)
{
  std::vector<CGAL_bof::Shape_description> d(files.size());
  std::vector<std::string> errors(files.size());
  Progress progress("describing", files.size(), o.quiet);
  std::unique_ptr<CGAL_bof::Description_cache> cache;
  if(!o.cache.empty()) cache = std::make_unique<CGAL_bof::Description_cache>(o.cache);
  std::atomic<std::size_t> loaded{0};
  std::mutex warn;
  CGAL_bof::internal::parallel_for(files.size(), o.threads, [&](std::size_t i) {
    try
    {
      bool from_cache = false;
      d[i] = CGAL_bof::internal::build_index::describe_file_with_cache(files[i], how, cache.get(), from_cache, [&](const std::string& w) {
        std::lock_guard<std::mutex> lock(warn);
        std::cerr << "bof: " << w << std::endl;
      });
      if(from_cache) ++loaded;
    }
    catch(const std::exception& e)
    {
      errors[i] = e.what();
    }
    progress.step(fs::path(files[i]).filename().string());
  });
  if(cache && !o.quiet) std::cerr << "description cache " << o.cache << ": " << loaded << " of " << files.size() << " read" << std::endl;
  std::vector<CGAL_bof::Shape_description> out;
  failed = 0;
  kept.clear();
  for(std::size_t i = 0; i < files.size(); ++i)
  {
    if(!errors[i].empty())
    {
      std::cerr << "bof: skipped " << errors[i] << std::endl;
      ++failed;
      continue;
    }
    kept.push_back(i);
    out.push_back(std::move(d[i]));
  }
  return out;
}

// Progress of build_shape_index() on stderr: a line per stage, rewritten at most once a second.
std::function<void(const std::string&, std::size_t, std::size_t)> index_progress(const Common& o, const std::string& rank)
{
  if(o.quiet) return nullptr;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last, rank](const std::string& stage, std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if(done != total && now - *last < std::chrono::seconds(1)) return;
    *last = now;
    std::cerr << stage << rank << " " << done << "/" << total << (done == total ? "\n" : "\r") << std::flush;
  };
}

template <class Communicator>
int run_index(const std::string& dir, const std::string& file, const std::string& methods, const std::string& labels_file,
              unsigned seed, std::size_t train_sample, std::size_t target_vertices, const std::string& search, const Common& o,
              const Communicator& comm)
{
  if(search == "hnsw") require_faiss("--search hnsw");
  const bool root = comm.rank() == 0;
  const std::vector<std::string> files = CGAL_bof::find_mesh_files(dir);
  if(files.empty()) throw CGAL_bof::Invalid_input(dir, "holds no mesh file (.off .ply .obj .stl)");
  std::vector<std::string> labels;
  if(!labels_file.empty())
  {
    std::size_t unlabelled = 0;
    labels = labels_of(files, labels_file, unlabelled);
    if(unlabelled && !o.quiet && root)
      std::cerr << "bof: " << unlabelled << " of " << files.size() << " meshes have no label in " << labels_file << std::endl;
  }
  std::vector<CGAL_bof::Index_source> sources(files.size());
  for(std::size_t i = 0; i < files.size(); ++i)
    sources[i] = {files[i], fs::relative(files[i], dir).replace_extension().generic_string(), labels.empty() ? std::string() : labels[i]};
  CGAL_bof::Index_build_options bo;
  bo.methods = split_list(methods);
  bo.train_sample = train_sample;
  bo.seed = seed;
  bo.number_of_threads = o.threads;
  bo.cache = o.cache;
  bo.description.target_vertices = target_vertices;
  const std::string rank = comm.size() > 1 ? " (rank 0 of " + std::to_string(comm.size()) + ")" : std::string();
  if(root) bo.progress = index_progress(o, rank);
  CGAL_bof::Index_build_report rep;
  CGAL_bof::Shape_index index = CGAL_bof::build_shape_index(sources, bo, &rep, comm);
  if(!root) return 0;
  for(const std::string& w : rep.warnings) std::cerr << "bof: " << w << std::endl;
  for(const auto& f : rep.failures) std::cerr << "bof: skipped " << f.reason << std::endl;
  if(index.size() == 0) throw CGAL_bof::Invalid_input(dir, "no mesh could be indexed");
  update_search_structures(index, search, o.quiet);
  index.save(file);
  if(!o.quiet)
  {
    std::cerr << std::fixed << std::setprecision(1) << "wrote " << file << ": " << index.size() << " models, " << index.number_of_methods()
              << (index.number_of_methods() == 1 ? " method" : " methods") << ", trained on " << rep.trained_on << (rep.trained_on < rep.indexed ? " (a sample)" : "") << " (sample "
              << rep.sample_seconds << " s, training " << rep.training_seconds << " s, describing and encoding " << rep.encoding_seconds
              << " s" << (comm.size() > 1 ? ", " + std::to_string(comm.size()) + " ranks" : std::string()) << ")";
    if(!rep.failures.empty()) std::cerr << ", " << rep.failures.size() << " meshes skipped";
    std::cerr << std::endl;
    if(!o.cache.empty()) std::cerr << "description cache " << o.cache << ": " << rep.cache_reads << " of " << rep.models << " read" << std::endl;
  }
  return rep.failures.empty() ? 0 : 1;
}

int run_add(const std::string& file, const std::vector<std::string>& meshes, const std::string& label, const Common& o)
{
  CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(file);
  std::vector<std::size_t> kept;
  std::size_t failed = 0;
  const std::vector<CGAL_bof::Shape_description> d = describe_files(meshes, index.description_options(), o, kept, failed);
  std::size_t added = 0;
  for(const auto& x : d)
  {
    try
    {
      index.add(x, label);
      ++added;
    }
    catch(const CGAL_bof::Invalid_input& e)
    {
      std::cerr << "bof: skipped " << e.what() << std::endl;
      ++failed;
    }
  }
  if(added)
  {
    update_search_structures(index, "auto", o.quiet);
    index.save(file);
  }
  if(!o.quiet) std::cerr << "added " << added << " models to " << file << " (now " << index.size() << ")" << std::endl;
  return failed ? 1 : 0;
}

// The mesh files under `dir` by model name, to find the meshes of an index's models: the name
// `bof index DIR` gives a file (its path relative to DIR without the extension) and, if no other
// file has its stem, its stem (the name `bof add` gives). The files are those of find_mesh_files().
std::map<std::string, std::string> meshes_by_name(const std::string& dir)
{
  const std::vector<std::string> files = CGAL_bof::find_mesh_files(dir);
  std::map<std::string, std::string> out;
  std::map<std::string, std::size_t> stems;
  for(const auto& f : files)
  {
    out.emplace(fs::relative(f, dir).replace_extension().generic_string(), f);
    ++stems[fs::path(f).stem().string()];
  }
  for(const auto& f : files)
    if(stems[fs::path(f).stem().string()] == 1) out.emplace(fs::path(f).stem().string(), f);
  return out;
}

// One row of the figure of `bof query --svg`: a query file and its answers.
struct Figure_row
{
  std::string file;
  std::vector<CGAL_bof::Index_match> matches;
};

// The figure of `bof query --svg`: one row per query, the query (prepared as it was described;
// grey, framed) then its answers in rank order, each captioned with its rank, name, distance and
// label, and coloured by its label when the index has labels (a fixed palette over the index's
// sorted labels). The answers' meshes are found by name in `by_name` (meshes_by_name() of
// `meshes_dir`) and prepared as `bof index` prepared them; one that is missing or unreadable is
// named on stderr and gets a captioned cell without mesh. Every mesh is simplified to 400 faces,
// fewer (down to 100) while the file exceeds 390 kB.
void write_query_svg(const std::string& svg, const std::vector<Figure_row>& rows, const CGAL_bof::Shape_index& index,
                     std::size_t method, const std::string& index_file, const std::string& meshes_dir,
                     const std::map<std::string, std::string>& by_name, const Common& o)
{
  // Every mesh file to draw, once.
  const std::size_t none = std::size_t(-1);
  std::vector<std::string> files;
  std::map<std::string, std::size_t> slot;
  auto slot_of = [&](const std::string& f) {
    const auto it = slot.emplace(f, files.size());
    if(it.second) files.push_back(f);
    return it.first->second;
  };
  std::vector<std::size_t> query_slot;
  std::vector<std::vector<std::size_t>> match_slot(rows.size());
  std::set<std::string> missing;
  std::size_t columns = 1;
  for(std::size_t r = 0; r < rows.size(); ++r)
  {
    query_slot.push_back(slot_of(rows[r].file));
    columns = std::max(columns, 1 + rows[r].matches.size());
    for(const auto& a : rows[r].matches)
    {
      const auto it = by_name.find(a.name);
      match_slot[r].push_back(it == by_name.end() ? none : slot_of(it->second));
      if(it == by_name.end() && missing.insert(a.name).second)
        std::cerr << "bof: " << meshes_dir << ": no mesh file for the model '" << a.name << "' (an empty cell in " << svg << ")"
                  << std::endl;
    }
  }
  std::vector<Mesh> mesh(files.size());
  std::vector<std::string> errors(files.size());
  Progress progress("reading the meshes of the figure", files.size(), o.quiet);
  CGAL_bof::internal::parallel_for(files.size(), o.threads, [&](std::size_t i) {
    try
    {
      CGAL_bof::read_triangle_mesh(files[i], mesh[i]);
    }
    catch(const std::exception& e)
    {
      errors[i] = e.what();
      mesh[i].clear();
    }
    progress.step(fs::path(files[i]).filename().string());
  });
  for(const auto& e : errors)
    if(!e.empty()) std::cerr << "bof: " << e << " (an empty cell in " << svg << ")" << std::endl;

  static const char* palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf"};
  const std::size_t colours = sizeof(palette) / sizeof(palette[0]);
  std::map<std::string, std::size_t> colour_of; // label -> palette entry, in sorted label order
  for(const auto& l : index.labels())
    if(!l.empty()) colour_of.emplace(l, 0);
  std::size_t c = 0;
  for(auto& x : colour_of) x.second = c++ % colours;
  auto rgb = [](const char* hex) {
    const unsigned long v = std::stoul(hex + 1, nullptr, 16);
    const Eigen::Vector3d full(double((v >> 16) & 255) / 255, double((v >> 8) & 255) / 255, double(v & 255) / 255);
    return Eigen::Vector3d(0.65 * full + 0.35 * Eigen::Vector3d::Ones()); // lighter, for the shading
  };

  std::ostringstream title;
  title << fs::path(index_file).filename().string() << " (" << index.size() << " models), method "
        << index.encoder(method).specification() << ": each query, then its " << columns - 1 << " nearest models";
  CGAL_bof::Svg_rendering_options opt;
  opt.width = 180;
  opt.height = 220;
  static const std::size_t steps[] = {400, 300, 220, 160, 100};
  std::uintmax_t size = 0;
  for(std::size_t faces : steps)
  {
    CGAL_bof::internal::parallel_for(mesh.size(), o.threads, [&](std::size_t i) { CGAL_bof::internal::simplify_for_drawing(mesh[i], faces); });
    std::vector<CGAL_bof::Svg_grid_panel> panels;
    for(std::size_t r = 0; r < rows.size(); ++r)
    {
      CGAL_bof::Svg_grid_panel q;
      CGAL_bof::internal::mesh_arrays(mesh[query_slot[r]], q.points, q.triangles);
      q.labels = {"query", fs::path(rows[r].file).filename().string()};
      q.framed = true;
      panels.push_back(std::move(q));
      for(std::size_t j = 0; j + 1 < columns; ++j)
      {
        CGAL_bof::Svg_grid_panel p;
        if(j < rows[r].matches.size())
        {
          const CGAL_bof::Index_match& a = rows[r].matches[j];
          if(match_slot[r][j] != none) CGAL_bof::internal::mesh_arrays(mesh[match_slot[r][j]], p.points, p.triangles);
          std::ostringstream d;
          d << "distance " << std::showpoint << std::setprecision(4) << a.distance;
          p.labels = {std::to_string(j + 1) + ". " + a.name, d.str()};
          if(!a.label.empty())
          {
            const char* colour = palette[colour_of[a.label]];
            p.labels.push_back(a.label);
            p.label_color = colour;
            p.mesh_color = rgb(colour);
          }
          if(p.points.empty()) p.labels.push_back("(no mesh)");
        }
        panels.push_back(std::move(p));
      }
    }
    CGAL_bof::write_mesh_svg_grid(svg, panels, columns, title.str(), opt);
    std::error_code ec;
    size = fs::file_size(svg, ec);
    if(ec || size <= 390000 || faces == steps[sizeof(steps) / sizeof(steps[0]) - 1])
    {
      if(!o.quiet)
        std::cerr << "wrote " << svg << ": " << rows.size() << " queries, " << columns - 1 << " answers each, " << (size + 500) / 1000
                  << " kB (meshes at " << faces << " faces at most)" << std::endl;
      break;
    }
  }
}

int run_query(const std::string& file, const std::vector<std::string>& meshes, std::size_t k, const std::string& method,
              const std::string& search, std::size_t ef_search, bool json, const std::string& svg, const std::string& meshes_dir,
              const Common& o)
{
  if(search == "hnsw") require_faiss("--search hnsw");
  const auto t0 = std::chrono::steady_clock::now();
  const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(file);
  const auto t1 = std::chrono::steady_clock::now();
  std::map<std::string, std::string> by_name; // the figure's mesh files, listed first: a bad folder fails before any work
  if(!svg.empty()) by_name = meshes_by_name(meshes_dir);
  std::vector<Figure_row> rows;
  std::size_t m = 0;
  if(!method.empty())
  {
    m = index.find_method(method);
    if(m == index.number_of_methods())
    {
      std::string known;
      for(std::size_t i = 0; i < index.number_of_methods(); ++i) known += (i ? ", " : "") + index.encoder(i).specification();
      throw CGAL_bof::Invalid_input(file, "has no method '" + method + "' (it has: " + known + ")");
    }
  }
  const bool hnsw = search == "hnsw" || (search == "auto" && have_faiss && index.search_structure_kind(m) == "faiss-hnsw");
#if CGAL_BOF_HAS_FAISS
  std::unique_ptr<CGAL_bof::Hnsw_search> graph;
  if(hnsw)
  {
    if(index.search_structure_kind(m).empty())
      throw CGAL_bof::Invalid_input(file, "has no HNSW graph for " + index.encoder(m).specification() +
                                              " (build it with `bof index --search hnsw`)");
    graph = std::make_unique<CGAL_bof::Hnsw_search>(CGAL_bof::Hnsw_search::from_index(index, m));
  }
#endif
  std::vector<std::size_t> kept;
  std::size_t failed = 0;
  Common q = o;
  q.quiet = o.quiet || meshes.size() == 1;
  const auto t2 = std::chrono::steady_clock::now();
  const std::vector<CGAL_bof::Shape_description> d = describe_files(meshes, index.description_options(), q, kept, failed);
  const auto t3 = std::chrono::steady_clock::now();
  auto seconds = [](std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  Json out = {{"index", file},
              {"method", index.encoder(m).specification()},
              {"search", hnsw ? "hnsw" : "exact"},
              {"seconds", {{"load_index", seconds(t0, t1)}, {"describe", seconds(t2, t3)}}},
              {"queries", Json::array()}};
  for(std::size_t j = 0; j < d.size(); ++j)
  {
    Json qj = {{"file", meshes[kept[j]]}, {"matches", Json::array()}};
    std::vector<CGAL_bof::Index_match> top;
    try
    {
      const auto a = std::chrono::steady_clock::now();
      const std::vector<float> x = index.encoder(m).encode(d[j]);
      const auto b = std::chrono::steady_clock::now();
#if CGAL_BOF_HAS_FAISS
      if(graph) top = graph->query_vector(index, m, x, k, ef_search);
      else
#endif
        top = index.query_vector(x, k, m, o.threads);
      qj["seconds"] = {{"encode", seconds(a, b)}, {"search", seconds(b, std::chrono::steady_clock::now())}};
    }
    catch(const CGAL_bof::Invalid_input& e)
    {
      std::cerr << "bof: skipped " << e.what() << std::endl;
      ++failed;
      continue;
    }
    if(!json) std::cout << meshes[kept[j]] << " (" << index.encoder(m).specification() << "):\n";
    for(std::size_t r = 0; r < top.size(); ++r)
    {
      if(json)
        qj["matches"].push_back({{"rank", r + 1}, {"name", top[r].name}, {"label", top[r].label}, {"distance", top[r].distance}});
      else
        std::cout << std::setw(4) << r + 1 << "  " << std::left << std::setw(24) << top[r].name << std::right << std::setw(12)
                  << std::setprecision(6) << top[r].distance << (top[r].label.empty() ? "" : "  " + top[r].label) << "\n";
    }
    out["queries"].push_back(qj);
    if(!svg.empty()) rows.push_back({meshes[kept[j]], std::move(top)});
  }
  if(json) std::cout << out.dump(2, ' ', false, Json::error_handler_t::replace) << std::endl;
  if(!svg.empty())
  {
    std::cout << std::flush;
    write_query_svg(svg, rows, index, m, file, meshes_dir, by_name, o);
  }
  return failed ? 1 : 0;
}

int run_info(const std::string& file, bool json)
{
  const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(file);
  std::map<std::string, std::size_t> classes;
  for(const auto& l : index.labels())
    if(!l.empty()) ++classes[l];
  Json j = {{"file", file}, {"format_version", CGAL_bof::Shape_index::format_version}, {"models", index.size()},
            {"target_vertices", index.description_options().target_vertices},
            {"labelled", 0}, {"classes", classes.size()}, {"methods", Json::array()}};
  std::size_t labelled = 0;
  for(const auto& c : classes) labelled += c.second;
  j["labelled"] = labelled;
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    const auto& e = index.encoder(m);
    j["methods"].push_back({{"specification", e.specification()},
                            {"metric", e.metric() == CGAL_bof::Vector_metric::L1 ? "L1" : "L2"},
                            {"dimension", e.dimension()},
                            {"search", index.search_structure_kind(m).empty() ? "exact" : index.search_structure_kind(m)}});
  }
  if(json)
  {
    std::cout << j.dump(2, ' ', false, Json::error_handler_t::replace) << std::endl;
    return 0;
  }
  std::cout << file << ": index format " << CGAL_bof::Shape_index::format_version << ", " << index.size() << " models ("
            << labelled << " labelled, " << classes.size() << " classes)\n";
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    const auto& e = index.encoder(m);
    std::cout << "  " << e.specification() << ": " << e.dimension() << " floats, "
              << (e.metric() == CGAL_bof::Vector_metric::L1 ? "L1" : "L2")
              << (index.search_structure_kind(m).empty() ? std::string() : ", search structure " + index.search_structure_kind(m)) << "\n";
  }
  return 0;
}

// For viewers: the prepared mesh (OFF), the mapping function on it (PLY with a per-vertex
// `quality`), the curves (OBJ polylines, one group per level), and a JSON summary.
int run_describe(const std::string& mesh_file, const std::string& out_dir, std::size_t target_vertices)
{
  namespace bp = CGAL_bof::parameters;
  Mesh mesh;
  CGAL_bof::Mesh_preparation_report report = CGAL_bof::read_triangle_mesh(mesh_file, mesh);
  CGAL_bof::simplify_triangle_mesh(mesh, target_vertices, &report);
  const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(mesh);
  std::vector<CGAL_bof::Closed_curve_3> curves;
  std::vector<Mesh::Vertex_index> features;
  auto mapping = mesh.add_property_map<Mesh::Vertex_index, double>("v:bof_mapping", 0).first;
  CGAL_bof::Level_curve_statistics stats;
  CGAL_bof::extract_shape_curves(mesh, basis, std::back_inserter(curves),
                                 bp::feature_points_output(std::back_inserter(features)).vertex_mapping_map(mapping).curve_statistics(&stats));
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if(ec) throw CGAL_bof::Invalid_input(out_dir, "cannot be created (" + ec.message() + ")");
  const std::string stem = (fs::path(out_dir) / fs::path(mesh_file).stem()).string();
  auto open = [](const std::string& f) {
    std::ofstream s(f);
    if(!s) throw CGAL_bof::Invalid_input(f, "cannot be written");
    s << std::setprecision(9);
    return s;
  };
  {
    std::ofstream s = open(stem + "_prepared.off");
    CGAL::IO::write_OFF(s, mesh);
  }
  {
    std::ofstream s = open(stem + "_mapping.ply");
    s << "ply\nformat ascii 1.0\nelement vertex " << mesh.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double quality\nelement face " << mesh.number_of_faces()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    std::map<Mesh::Vertex_index, std::size_t> id;
    for(auto v : mesh.vertices())
    {
      const std::size_t n = id.size();
      id[v] = n;
      s << mesh.point(v) << " " << mapping[v] << "\n";
    }
    for(auto f : mesh.faces())
    {
      s << "3";
      for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) s << " " << id[v];
      s << "\n";
    }
  }
  {
    std::ofstream s = open(stem + "_curves.obj");
    s << "# closed level curves of " << mesh_file << " (in the prepared mesh's frame), one group per level\n";
    std::size_t base = 1;
    int level = -1;
    for(const auto& c : curves)
    {
      if(c.level != level) s << "g level_" << (level = c.level) << "\n";
      for(std::size_t i = 0; i < c.size(); ++i)
      {
        const Eigen::Vector3d p = c.position(i);
        s << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
      }
      s << "l";
      for(std::size_t i = 0; i < c.size(); ++i) s << " " << base + i;
      s << " " << base << "\n";
      base += c.size();
    }
  }
  Json j = {{"file", mesh_file}, {"preparation", report.summary()}, {"vertices", mesh.number_of_vertices()},
            {"faces", mesh.number_of_faces()}, {"feature_points", features.size()}, {"curves", curves.size()},
            {"open_loops_dropped", stats.open_loops_dropped}, {"tiny_loops_dropped", stats.tiny_loops_dropped},
            {"curves_per_level", stats.curves_per_level}, {"eigenvalues", Json::array()}};
  for(std::size_t i = 0; i < basis.size(); ++i) j["eigenvalues"].push_back(basis.eigenvalue(i));
  {
    std::ofstream s = open(stem + "_description.json");
    s << j.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  }
  std::cout << "wrote " << stem << "_{prepared.off,mapping.ply,curves.obj,description.json}: " << curves.size() << " curves, "
            << features.size() << " feature points" << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"bof: 3D-model retrieval by bags of closed curves. Build an index of a folder of meshes once, then query it "
               "with meshes it has never seen."};
  app.require_subcommand(1);
  Common common;
  auto add_common = [&](CLI::App* c) {
    c->add_option("--threads", common.threads, "threads (0: all cores; results do not depend on it)")->check(CLI::NonNegativeNumber);
    c->add_flag("--quiet", common.quiet, "no progress on stderr");
  };
  auto add_cache = [&](CLI::App* c) {
    c->add_option("--cache", common.cache,
                  "folder of the description cache: a mesh described once is read from it afterwards (none by default)");
  };
  std::string file, dir, methods = "bof", labels, method, out_dir, label, svg, svg_meshes;
  std::vector<std::string> meshes;
  std::size_t k = 10;
  unsigned seed = 0;
  bool json = false;

  CLI::App* index = app.add_subcommand("index", "describe every mesh of a folder (recursively), train the methods, write the index");
  index->add_option("DIR", dir, "folder of meshes (.off .ply .obj .stl)")->required();
  index->add_option("-o,--output", file, "the index file to write")->required();
  std::string known;
  for(const auto& n : CGAL_bof::Method_registry::instance().names()) known += (known.empty() ? "" : ", ") + n;
  index->add_option("--methods", methods, "comma-separated methods, each name[:key=value...] (" + known + ")")->capture_default_str();
  index->add_option("--labels", labels, "a .cla or classes.csv file giving the class of the meshes (optional)");
  index->add_option("--seed", seed, "seed of every random choice of training (and of the training sample)")->capture_default_str();
  std::size_t train_sample = 500, index_target_vertices = 0;
  index->add_option("--train-sample", train_sample,
                    "train on at most N models, a seeded sample of the collection (0: all); the others are described, encoded "
                    "and dropped one at a time, so memory does not grow with the collection")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  index->add_option("--target-vertices", index_target_vertices,
                    "simplify every mesh to about N vertices before its eigenbasis (edge collapse; 0: as read); recorded in the "
                    "index, so that `bof add` and `bof query` describe their meshes the same way")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  std::string index_search = "auto";
  index->add_option("--search", index_search,
                    "the search structures kept with the index: auto (an HNSW graph per method from " + std::to_string(hnsw_threshold) +
                        " models on, when FAISS is built in), exact (none), hnsw (always; needs FAISS)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "exact", "hnsw"}));
  add_common(index);
  add_cache(index);

  CLI::App* add = app.add_subcommand("add", "describe and encode meshes with the index's trained methods and append them");
  add->add_option("FILE", file, "the index file")->required();
  add->add_option("MESH", meshes, "mesh files")->required();
  add->add_option("--label", label, "the label of the added meshes");
  add_common(add);
  add_cache(add);

  CLI::App* query = app.add_subcommand("query", "the k nearest models of each mesh");
  query->add_option("FILE", file, "the index file")->required();
  query->add_option("MESH", meshes, "mesh files")->required();
  query->add_option("-k", k, "number of answers per mesh")->capture_default_str()->check(CLI::PositiveNumber);
  query->add_option("--method", method, "the method to search with (default: the index's first)");
  query->add_flag("--json", json, "JSON on stdout");
  std::string query_search = "auto";
  std::size_t ef_search = 0;
  query->add_option("--search", query_search,
                    "auto (the index's HNSW graph if it has one and FAISS is built in, else exact), exact (every model), hnsw")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "exact", "hnsw"}));
  query->add_option("--ef-search", ef_search,
                    "with HNSW: candidates taken from the graph and ranked by the exact distance (0: max(64, 2k))")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::Option* svg_option =
      query->add_option("--svg", svg,
                        "also draw the answers in this SVG file: one row per mesh, the mesh (prepared as the query is) then its k "
                        "answers in rank order, captioned with rank, name, distance and label, coloured by label when the index "
                        "has labels; meshes simplified to 400 faces, down to 100 while the file exceeds 390 kB");
  CLI::Option* meshes_option =
      query->add_option("--meshes", svg_meshes,
                        "with --svg (required): the folder of the index's meshes, searched recursively (.off .ply .obj .stl) for "
                        "the file of each answer by its model name, as `bof index` named it (path in the folder without the "
                        "extension, or the file stem); an answer not found is named on stderr and drawn as an empty cell");
  svg_option->needs(meshes_option);
  meshes_option->needs(svg_option);
  add_common(query);
  add_cache(query);

  CLI::App* info = app.add_subcommand("info", "what an index holds");
  info->add_option("FILE", file, "the index file")->required();
  info->add_flag("--json", json, "JSON on stdout");

  CLI::App* describe = app.add_subcommand("describe", "the prepared mesh, its mapping function and closed curves, for viewers");
  describe->add_option("MESH", file, "a mesh file")->required();
  describe->add_option("--out", out_dir, "output folder")->required();
  std::size_t target_vertices = 0;
  describe->add_option("--target-vertices", target_vertices,
                       "simplify the mesh to about N vertices first (edge collapse; default 0: as read; N >= 100)")
      ->check(CLI::NonNegativeNumber);

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    const int code = app.exit(e);
    return e.get_exit_code() == 0 ? code : 2;
  }
  try
  {
    if(*index)
    {
      // under mpirun (Open MPI, or an MPI of the PMI family) the ranks build the index together
      const bool mpirun = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
#if CGAL_BOF_HAS_MPI
      if(mpirun)
      {
        boost::mpi::environment env(argc, argv, boost::mpi::threading::funneled);
        const CGAL_bof::Mpi_communicator comm;
        try
        {
          const int code = run_index(dir, file, methods, labels, seed, train_sample, index_target_vertices, index_search, common, comm);
          comm.barrier(); // the other ranks wait for rank 0's writing asleep, not spinning in MPI_Finalize
          return code;
        }
        catch(const std::exception& e)
        {
          // every rank throws the same error for a bad option or method (nothing was written): leave together
          std::cerr << "bof: rank " << comm.rank() << " of " << comm.size() << ": " << e.what() << std::endl;
          env.abort(1);
        }
      }
#else
      const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
      if(mpirun && (!n || std::string(n) != "1"))
        throw CGAL_bof::Invalid_input("bof index", "run under mpirun, but this bof was built without MPI (configure with "
                                                   "-DCGAL_BOF_WITH_MPI=ON and Debian's libboost-mpi-dev): every rank would build "
                                                   "the whole index; run it without mpirun or rebuild it");
#endif
      return run_index(dir, file, methods, labels, seed, train_sample, index_target_vertices, index_search, common, CGAL_bof::Single_process_communicator());
    }
    if(*add) return run_add(file, meshes, label, common);
    if(*query) return run_query(file, meshes, k, method, query_search, ef_search, json, svg, svg_meshes, common);
    if(*info) return run_info(file, json);
    if(*describe) return run_describe(file, out_dir, target_vertices);
  }
  catch(const std::exception& e)
  {
    std::cerr << "bof: " << e.what() << std::endl;
    return 1;
  }
  return 2;
}
