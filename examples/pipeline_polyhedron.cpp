// The pipeline stage by stage on CGAL::Polyhedron_3 (every stage takes any FaceListGraph triangle
// mesh; the other examples use CGAL::Surface_mesh). Usage:
//   pipeline_polyhedron [a.off b.off]       (default: two poses of a synthetic humanoid)
// Per mesh: prepare, eigenbasis, feature points, mapping function (into a property map over a
// std::map), closed level curves; then elastic distances between curves of the two meshes.
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Feature_points/detect_feature_points.h>
#include <CGAL_bof/Level_curves/extract_level_curves.h>
#include <CGAL_bof/Mapping_function/compute_mapping_function.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace bp = CGAL_bof::parameters;

struct Shape
{
  CGAL_bof::Laplace_beltrami_eigenbasis basis;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  // The longest curve of a level (nullptr if the level has none).
  const CGAL_bof::Closed_curve_3* longest(int level) const
  {
    const CGAL_bof::Closed_curve_3* best = nullptr;
    for(const auto& c : curves)
      if(c.level == level && (best == nullptr || c.length > best->length)) best = &c;
    return best;
  }
};

Shape describe(const std::string& name, Polyhedron& P)
{
  Shape d;
  std::cout << name << ": " << num_vertices(P) << " vertices\n";
  d.basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(P, bp::number_of_eigenpairs(100)); // stage 1
  std::cout << "  eigenvalues " << d.basis.eigenvalue(1) << ", " << d.basis.eigenvalue(2) << ", ..., " << d.basis.eigenvalue(99) << '\n';

  std::vector<vertex_descriptor> features; // stage 2: extremities, as vertex handles
  CGAL_bof::detect_feature_points(P, d.basis, std::back_inserter(features));
  std::cout << "  " << features.size() << " feature points:";
  for(vertex_descriptor v : features) std::cout << " (" << v->point() << ")";

  std::map<vertex_descriptor, double> F; // stage 3: Polyhedron_3 has no vertex property; a std::map serves
  auto F_map = boost::make_assoc_property_map(F);
  const vertex_descriptor source = CGAL_bof::compute_mapping_function(P, d.basis, features, F_map);
  std::cout << "\n  mapping function: F(source) = " << F[source] << " at (" << source->point() << ")\n";

  CGAL_bof::Level_curve_statistics stats; // stage 4: closed level curves at 25 levels, 100 samples each
  CGAL_bof::extract_level_curves(P, F_map, std::back_inserter(d.curves), bp::number_of_levels(25).curve_statistics(&stats));
  std::cout << "  " << d.curves.size() << " closed curves, per level:";
  for(std::size_t n : stats.curves_per_level) std::cout << ' ' << n;
  std::cout << '\n';
  return d;
}

int main(int argc, char** argv)
{
  try
  {
    Polyhedron A, B;
    const bool files = argc >= 3;
    if(files) // stage 0: read, repair the polygon soup, keep the largest component, unit area
    {
      CGAL_bof::read_triangle_mesh(argv[1], A);
      CGAL_bof::read_triangle_mesh(argv[2], B);
    }
    else // the same synthetic model (proportions 0) in two poses; stage 0 on the meshes in memory
    {
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::HUMANOID, 0, 1, A, bp::pose_index(0).target_number_of_vertices(1500));
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::HUMANOID, 0, 1, B, bp::pose_index(1).target_number_of_vertices(1500));
      CGAL_bof::prepare_triangle_mesh(A);
      CGAL_bof::prepare_triangle_mesh(B);
    }
    const Shape a = describe(files ? argv[1] : "A (humanoid, pose 0)", A);
    const Shape b = describe(files ? argv[2] : "B (humanoid, pose 1)", B);

    // Stage 5: elastic shape distance (square-root velocity; best rotation, start point and
    // reparametrisation) between the longest curves of the same level of A and B.
    const CGAL_bof::Elastic_closed_curve_distance elastic;
    for(int level : {3, 8, 13, 18, 23})
      if(a.longest(level) && b.longest(level))
      {
        std::cout << "level " << level << ": elastic distance A-B " << elastic(*a.longest(level), *b.longest(level)) << " rad";
        if(a.longest(1)) std::cout << " (to A's level-1 curve: " << elastic(*a.longest(level), *a.longest(1)) << ")";
        std::cout << '\n';
      }

    // A baseline on the same eigenbases: the ShapeDNA distance of the two meshes.
    std::cout << "ShapeDNA distance A-B: "
              << CGAL_bof::Shapedna_distance()(CGAL_bof::compute_shapedna(a.basis), CGAL_bof::compute_shapedna(b.basis)) << '\n';
  }
  catch(const std::exception& e) // CGAL_bof::Invalid_input names the file and the reason
  {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
