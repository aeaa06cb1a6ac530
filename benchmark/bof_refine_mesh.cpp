// Real-resolution test meshes from the SHREC'10 / McGill copies (about 1,000 vertices): reads a
// mesh (stage 0 of the pipeline), applies Loop and then √3 subdivision steps (CGAL's
// Subdivision_method_3), and writes an ASCII OFF file. A closed genus-0 mesh of V vertices has
// 4V − 6 after one Loop step and 3V − 4 after one √3 step, so from 1,002 vertices:
// --loop 1 → 4,002; --loop 2 → 16,002; --loop 2 --sqrt3 1 → 48,002.
// Used by benchmark/compare_eigensolvers.py and benchmark/resolution_table.sh (the speed issue's
// per-resolution tables); the meshes are generated, never committed.
//
// Usage: bof_refine_mesh IN OUT [--loop N] [--sqrt3 N]
#include <CGAL_bof/Preparation/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc < 3)
  {
    std::cerr << "usage: bof_refine_mesh IN OUT [--loop N] [--sqrt3 N]\n";
    return 2;
  }
  int loop = 0, sqrt3 = 0;
  for(int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if((a == "--loop" || a == "--sqrt3") && i + 1 < argc)
    {
      const int n = std::stoi(argv[++i]);
      if(n < 0 || n > 6) { std::cerr << "bof_refine_mesh: " << a << " must be in [0, 6]\n"; return 2; }
      (a == "--loop" ? loop : sqrt3) = n;
    }
    else { std::cerr << "bof_refine_mesh: unknown argument '" << a << "'\n"; return 2; }
  }
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(argv[1], tm);
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  namespace params = CGAL::parameters;
  if(loop > 0) CGAL::Subdivision_method_3::Loop_subdivision(tm, params::number_of_iterations(loop));
  if(sqrt3 > 0) CGAL::Subdivision_method_3::Sqrt3_subdivision(tm, params::number_of_iterations(sqrt3));
  if(!CGAL::IO::write_polygon_mesh(argv[2], tm, params::stream_precision(17)))
  {
    std::cerr << "bof_refine_mesh: cannot write " << argv[2] << '\n';
    return 1;
  }
  std::cout << argv[2] << ": " << tm.number_of_vertices() << " vertices, " << tm.number_of_faces() << " faces\n";
  return 0;
}
