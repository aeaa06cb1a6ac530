// Robustness sweep: stages 0-4 on every mesh of one or more folders; every mesh either yields
// closed curves or a reported reason. Prints a summary (outcome -> count) and writes one line
// per mesh to a TSV file.
//
//   bof_robustness_sweep [--threads N] [--out sweep.tsv] DIR [DIR ...]
//   (DIR: a folder of meshes, or a dataset folder with a meshes/ subfolder)
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

struct Outcome
{
  std::string file, outcome, detail;
  std::size_t curves = 0, feature_points = 0, vertices = 0;
  double seconds = 0;
};

int main(int argc, char** argv)
{
  std::size_t threads = 0;
  std::string out = "sweep.tsv";
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--threads" && i + 1 < argc) threads = std::stoul(argv[++i]);
    else if(a == "--out" && i + 1 < argc) out = argv[++i];
    else
    {
      fs::path dir(a);
      if(fs::is_directory(dir / "meshes")) dir /= "meshes";
      if(!fs::is_directory(dir)) { std::cerr << "bof_robustness_sweep: not a folder: " << a << "\n"; return 2; }
      std::vector<std::string> here;
      for(const auto& e : fs::directory_iterator(dir))
        if(e.is_regular_file()) here.push_back(e.path().string());
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    }
  }
  if(files.empty()) { std::cerr << "usage: bof_robustness_sweep [--threads N] [--out FILE] DIR [DIR ...]\n"; return 2; }
  std::vector<Outcome> results(files.size());
  std::mutex mutex;
  std::size_t done = 0;
  CGAL_bof::internal::parallel_for(files.size(), threads, [&](std::size_t i) {
    Outcome& r = results[i];
    r.file = files[i];
    const auto t0 = std::chrono::steady_clock::now();
    try
    {
      Mesh tm;
      std::vector<CGAL_bof::Closed_curve_3> curves;
      std::vector<Mesh::Vertex_index> fp;
      CGAL_bof::Level_curve_statistics st;
      const CGAL_bof::Mesh_preparation_report rep = CGAL_bof::read_triangle_mesh(files[i], tm);
      CGAL_bof::extract_shape_curves(tm, std::back_inserter(curves),
                                     bp::feature_points_output(std::back_inserter(fp)).curve_statistics(&st));
      r.curves = curves.size();
      r.feature_points = fp.size();
      r.vertices = num_vertices(tm);
      bool finite = true;
      for(const auto& c : curves) finite = finite && c.samples().allFinite();
      if(!finite) { r.outcome = "BUG: non-finite curve"; }
      else if(curves.empty()) { r.outcome = "no closed curve"; r.detail = std::to_string(st.open_loops_dropped) + " open loops"; }
      else
      {
        const bool repaired = rep.non_manifold_points_duplicated + rep.invalid_polygons_removed + rep.duplicate_points_merged + rep.polygons_reoriented +
                                  rep.components_dropped + rep.isolated_vertices_removed + rep.polygons_triangulated > 0 ||
                              rep.orientation_reversed;
        r.outcome = rep.boundary_edges > 0 ? (repaired ? "curves (repaired, with boundary)" : "curves (with boundary)")
                                            : (repaired ? "curves (repaired)" : "curves");
        r.detail = rep.summary();
      }
    }
    catch(const CGAL_bof::Invalid_input& e) { r.outcome = "invalid input"; r.detail = e.what(); }
    catch(const CGAL_bof::Numerical_error& e) { r.outcome = "numerical error"; r.detail = e.what(); }
    catch(const std::exception& e) { r.outcome = "BUG: unexpected exception"; r.detail = e.what(); }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mutex);
    if(++done % 50 == 0 || done == files.size()) std::cerr << "[sweep] " << done << "/" << files.size() << "\n";
  });
  std::ofstream tsv(out);
  tsv << "file\toutcome\tvertices\tfeature_points\tcurves\tseconds\tdetail\n";
  std::map<std::string, std::size_t> count;
  std::vector<double> secs;
  for(const auto& r : results)
  {
    tsv << r.file << '\t' << r.outcome << '\t' << r.vertices << '\t' << r.feature_points << '\t' << r.curves << '\t'
        << r.seconds << '\t' << r.detail << '\n';
    ++count[r.outcome];
    secs.push_back(r.seconds);
  }
  std::sort(secs.begin(), secs.end());
  std::cout << "| outcome | meshes |\n|---|---|\n";
  for(const auto& [o, n] : count) std::cout << "| " << o << " | " << n << " |\n";
  std::cout << "\n" << files.size() << " meshes; median " << secs[secs.size() / 2] << " s per mesh (stages 0-4); details in "
            << out << "\n";
  for(const auto& r : results)
    if(r.outcome.rfind("BUG", 0) == 0) return 1;
  return 0;
}
