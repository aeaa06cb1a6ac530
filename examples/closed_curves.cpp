// Stages 2-4 on one mesh, with every intermediate result written for a viewer:
//   closed_curves [mesh.off] [OUT_PREFIX]     (defaults: a synthetic humanoid, "closed_curves")
// writes OUT_PREFIX_mapping.ply (the mapping function as vertex colours), OUT_PREFIX.polylines.txt
// and OUT_PREFIX_curves.ply (the curves), OUT_PREFIX_features.xyz (the feature points) and
// OUT_PREFIX_mapping.svg and OUT_PREFIX_curves.svg (renderings: F with the feature points; the
// curves with the source point).
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_mesh_svg.h>
#include <CGAL_bof/IO/write_visualization.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  const std::string prefix = argc > 2 ? argv[2] : "closed_curves";
  try
  {
    Mesh mesh;
    if(argc > 1 && std::string(argv[1]) != "-")
      CGAL_bof::read_triangle_mesh(argv[1], mesh);
    else
    {
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::HUMANOID, 0, 1, mesh);
      CGAL_bof::prepare_triangle_mesh(mesh);
    }
    // The mapping function goes to a Surface_mesh property map; curves to an output iterator.
    auto mapping = mesh.add_property_map<vertex_descriptor, double>("v:mapping", 0.0).first;
    std::vector<vertex_descriptor> features;
    vertex_descriptor source;
    CGAL_bof::Level_curve_statistics stats;
    std::vector<CGAL_bof::Closed_curve_3> curves;
    CGAL_bof::extract_shape_curves(mesh, std::back_inserter(curves),
                                   bp::vertex_mapping_map(mapping)
                                       .feature_points_output(std::back_inserter(features))
                                       .source_vertex_output(&source)
                                       .curve_statistics(&stats));
    std::cout << features.size() << " feature points, source vertex " << source << ", " << curves.size()
              << " closed curves on " << stats.levels - stats.empty_levels << " of " << stats.levels << " levels ("
              << stats.open_loops_dropped << " open and " << stats.tiny_loops_dropped << " tiny loops dropped)\n";

    CGAL_bof::write_colored_mesh_ply(prefix + "_mapping.ply", mesh, mapping);
    CGAL_bof::write_curves_polylines(prefix + ".polylines.txt", curves);
    CGAL_bof::write_curves_ply(prefix + "_curves.ply", curves);
    CGAL_bof::write_points_xyz(prefix + "_features.xyz", mesh, features);
    std::vector<double> values(num_vertices(mesh));
    for(vertex_descriptor v : vertices(mesh)) values[v.idx()] = mapping[v];
    CGAL_bof::Svg_rendering_options view;
    view.title = "mapping function F/F(s), " + std::to_string(features.size()) + " feature points";
    CGAL_bof::write_mesh_svg(prefix + "_mapping.svg", mesh, values, {}, features, view);
    view.title = std::to_string(curves.size()) + " closed curves on " + std::to_string(stats.levels - stats.empty_levels) + " levels";
    CGAL_bof::write_mesh_svg(prefix + "_curves.svg", mesh, {}, curves, std::vector<vertex_descriptor>{source}, view);
    std::cout << "wrote " << prefix << "_mapping.ply, .polylines.txt, _curves.ply, _features.xyz, _mapping.svg, _curves.svg\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
