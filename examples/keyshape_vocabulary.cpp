// Stage 6: the vocabulary of keyshapes learnt from the closed curves of a collection. Usage:
//   keyshape_vocabulary [mesh1.off mesh2.off ...] [--k K] [--svg PREFIX]
// Without meshes: 6 synthetic shapes (2 humanoids, 2 octopuses, 2 pliers). Prints the number of
// curves of every keyshape. With --svg, also writes PREFIX_keyshapes.svg: every keyshape (the
// cluster centre mapped back to a curve), largest cluster first, with the curve of the
// collection nearest to the centre (in word space) aligned onto it.
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_curves_svg.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string svg_prefix;
  int k = 32;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else if(a == "--k" && i + 1 < argc) k = std::stoi(argv[++i]);
    else files.push_back(a);
  }
  try
  {
    // Stages 0-4 per shape: the closed curves.
    std::vector<std::vector<CGAL_bof::Closed_curve_3>> curves;
    const std::size_t shapes = files.empty() ? 6 : files.size();
    for(std::size_t i = 0; i < shapes; ++i)
    {
      Mesh mesh;
      if(!files.empty()) CGAL_bof::read_triangle_mesh(files[i], mesh);
      else
      {
        const CGAL_bof::Synthetic_class c[] = {CGAL_bof::Synthetic_class::HUMANOID, CGAL_bof::Synthetic_class::OCTOPUS,
                                               CGAL_bof::Synthetic_class::PLIERS};
        CGAL_bof::make_synthetic_model(c[i / 2], i % 2, 1, mesh, bp::target_number_of_vertices(1000));
        CGAL_bof::prepare_triangle_mesh(mesh);
      }
      curves.emplace_back();
      CGAL_bof::extract_shape_curves(mesh, std::back_inserter(curves.back()));
    }
    std::vector<const CGAL_bof::Closed_curve_3*> all; // the curves of the collection
    for(const auto& shape : curves)
      for(const CGAL_bof::Closed_curve_3& c : shape) all.push_back(&c);

    // Stage 6: tangent-space k-means (the default), K keyshapes.
    const CGAL_bof::Keyshape_vocabulary vocabulary =
        CGAL_bof::build_keyshape_vocabulary(all, bp::number_of_keyshapes(k).random_seed(0));

    // The size of every cluster and its member nearest to the centre, in word space.
    const std::size_t K = vocabulary.size();
    std::vector<std::size_t> size(K, 0), nearest(K, 0);
    std::vector<double> best(K, std::numeric_limits<double>::infinity());
    for(std::size_t i = 0; i < all.size(); ++i)
    {
      const std::size_t w = static_cast<std::size_t>(vocabulary.training_words[i]);
      ++size[w];
      const double d = (vocabulary.training_features.row(Eigen::Index(i)) - vocabulary.centers.row(Eigen::Index(w))).squaredNorm();
      if(d < best[w]) { best[w] = d; nearest[w] = i; }
    }
    std::vector<std::size_t> order(K);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
    std::cout << all.size() << " curves of " << shapes << " shapes, " << K << " keyshapes; curves per keyshape:";
    for(std::size_t w : order) std::cout << ' ' << size[w];
    std::cout << '\n';

    if(!svg_prefix.empty())
    {
      std::vector<CGAL_bof::Svg_curves_panel> panels;
      for(std::size_t w : order)
      {
        if(size[w] == 0) continue;
        CGAL_bof::Svg_curve keyshape, member;
        keyshape.samples = vocabulary.keyshapes[w].samples();
        const CGAL_bof::Closed_curve_3& c = *all[nearest[w]];
        member.samples = CGAL_bof::apply_alignment(c.samples(), vocabulary.embedding.distance.align(vocabulary.keyshapes[w], c));
        member.color = Eigen::Vector3d(0.85, 0.37, 0.0);
        member.width = 1.0;
        member.mark_start = keyshape.mark_start = false;
        panels.push_back({std::to_string(size[w]) + (size[w] == 1 ? " curve" : " curves"), {keyshape, member}, {}});
      }
      CGAL_bof::Svg_curves_options fig;
      fig.panel_width = fig.panel_height = 110;
      fig.columns = 8;
      fig.font_size = 11;
      CGAL_bof::write_curves_svg(svg_prefix + "_keyshapes.svg", panels, fig);
      std::cout << "wrote " << svg_prefix << "_keyshapes.svg\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
