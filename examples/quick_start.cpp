// Quick start: describe one shape by its closed curves (stages 0-4 of the pipeline).
//   quick_start [mesh.off]     (without argument: a synthetic quadruped)
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  Mesh mesh;
  try
  {
    if(argc > 1)
      CGAL_bof::read_triangle_mesh(argv[1], mesh); // stage 0: read, repair, unit area
    else
    {
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::QUADRUPED, 0, 1, mesh);
      CGAL_bof::prepare_triangle_mesh(mesh);
    }

    // Stages 1-4: eigenbasis, feature points, commute-time mapping function, 25 levels of curves.
    std::vector<CGAL_bof::Closed_curve_3> curves;
    std::vector<Mesh::Vertex_index> feature_points;
    CGAL_bof::extract_shape_curves(mesh, std::back_inserter(curves),
                                   bp::number_of_eigenpairs(100).number_of_levels(25)
                                       .feature_points_output(std::back_inserter(feature_points)));

    std::cout << num_vertices(mesh) << " vertices, " << feature_points.size() << " feature points, "
              << curves.size() << " closed curves of " << curves.front().size() << " samples\n";
    for(const CGAL_bof::Closed_curve_3& c : curves)
      if(c.loop == 0 && c.level % 5 == 0)
        std::cout << "  level " << c.level << ": first curve has length " << c.length << '\n';
  }
  catch(const std::exception& e) // CGAL_bof::Invalid_input names the file and the reason
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
