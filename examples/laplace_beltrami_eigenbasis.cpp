// Stage 1: the Laplace-Beltrami eigenbasis of a mesh, computed once and queried.
//   laplace_beltrami_eigenbasis [mesh.off] [--eigenfunction I | --hks T] [--k K] [--out FILE.ply]
//                               [--svg PREFIX]
// Prints the first eigenvalues and the timings, and writes a PLY coloured by the I-th
// eigenfunction (0-based: default 1, the Fiedler vector) or by the heat kernel signature at time T.
// With --svg, also PREFIX_eigenfunctions.svg: the eigenfunctions 1, 2, 4 and 9 (phi_2, phi_3, phi_5
// and phi_10 when counted from 1, as in the manual) side by side, 0 in the middle of the colour ramp.
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_mesh_svg.h>
#include <CGAL_bof/IO/write_visualization.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  std::string file, out = "eigenbasis.ply", svg_prefix;
  std::size_t k = 100, which = 1;
  double hks_time = -1;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--eigenfunction" && i + 1 < argc) which = std::stoul(argv[++i]);
    else if(a == "--hks" && i + 1 < argc) hks_time = std::stod(argv[++i]);
    else if(a == "--k" && i + 1 < argc) k = std::stoul(argv[++i]);
    else if(a == "--out" && i + 1 < argc) out = argv[++i];
    else if(a == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else file = a;
  }
  try
  {
    Mesh mesh;
    auto t0 = std::chrono::steady_clock::now();
    if(!file.empty()) CGAL_bof::read_triangle_mesh(file, mesh);
    else { CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::OCTOPUS, 0, 1, mesh); CGAL_bof::prepare_triangle_mesh(mesh); }
    auto t1 = std::chrono::steady_clock::now();
    const CGAL_bof::Laplace_beltrami_eigenbasis basis =
        CGAL_bof::compute_laplace_beltrami_eigenbasis(mesh, bp::number_of_eigenpairs(k));
    auto t2 = std::chrono::steady_clock::now();
    std::cout << num_vertices(mesh) << " vertices; preparation " << std::chrono::duration<double>(t1 - t0).count()
              << " s, " << k << " eigenpairs " << std::chrono::duration<double>(t2 - t1).count() << " s ("
              << basis.solver_report().operations << " linear solves)\nfirst eigenvalues (unit area):";
    for(std::size_t i = 0; i < std::min<std::size_t>(10, basis.size()); ++i) std::cout << ' ' << basis.eigenvalue(i);
    std::cout << '\n';
    if(which >= basis.size()) throw std::runtime_error("--eigenfunction must be below k");
    auto value = mesh.add_property_map<Mesh::Vertex_index, double>("v:value", 0.0).first;
    for(auto v : vertices(mesh))
      value[v] = hks_time > 0 ? basis.heat_kernel_signature(hks_time, v.idx()) : basis.eigenfunction(which)[v.idx()];
    CGAL_bof::write_colored_mesh_ply(out, mesh, value);
    std::cout << "wrote " << out << " coloured by " << (hks_time > 0 ? "the heat kernel signature at t = " + std::to_string(hks_time)
                                                                     : "eigenfunction " + std::to_string(which)) << '\n';
    if(!svg_prefix.empty())
    {
      std::vector<CGAL_bof::Svg_mesh_panel> panels;
      for(std::size_t i : {1, 2, 4, 9})
        if(i < basis.size())
        {
          CGAL_bof::Svg_mesh_panel p;
          for(auto v : vertices(mesh)) p.values.push_back(basis.eigenfunction(i)[v.idx()]);
          std::ostringstream title;
          title << "\u03c6" << i + 1 << ", \u03bb = " << std::fixed << std::setprecision(2) << basis.eigenvalue(i);
          p.title = title.str();
          panels.push_back(p);
        }
      CGAL_bof::Svg_rendering_options view;
      view.width = 300;
      view.height = 220;
      view.symmetric_value_range = true;
      CGAL_bof::write_mesh_svg_panels(svg_prefix + "_eigenfunctions.svg", mesh, panels, 4, view);
      std::cout << "wrote " << svg_prefix << "_eigenfunctions.svg\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
