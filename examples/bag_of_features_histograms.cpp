// Stage 7: the histograms of the bag of closed curves, keyshape x level band. Usage:
//   bag_of_features_histograms [mesh1.off mesh2.off ...] [--show NAME,NAME,...] [--svg PREFIX]
// The vocabulary is learnt from the curves of all the meshes (without meshes: 6 synthetic shapes,
// 2 humanoids, 2 octopuses, 2 pliers) and the histograms are those of the library's default
// configuration, bof: 32 keyshapes with the relative size of the curves (size weight 0.35), one
// soft vote per curve in the bins of its level band, 25 bands (one per level), raw counts.
// Prints the L1 distances between the shown shapes (file stems; default: the first three). With
// --svg, also PREFIX_histograms.svg: their histograms as heat maps on one colour scale, one row
// per level band (level 1, at the feature points, at the top), one column per keyshape (largest
// cluster first).
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_heatmap_svg.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <sstream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  std::vector<std::string> files, names, show;
  std::string svg_prefix;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else if(a == "--show" && i + 1 < argc)
    {
      std::stringstream list(argv[++i]);
      for(std::string name; std::getline(list, name, ',');) show.push_back(name);
    }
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
      names.push_back(files.empty() ? std::string(i < 2 ? "humanoid " : i < 4 ? "octopus " : "pliers ") + std::to_string(i % 2)
                                    : std::filesystem::path(files[i]).stem().string());
      curves.emplace_back();
      CGAL_bof::extract_shape_curves(mesh, std::back_inserter(curves.back()));
    }
    std::vector<const CGAL_bof::Closed_curve_3*> all; // the curves of the collection, shape after shape
    std::vector<std::size_t> first = {0};
    for(const auto& shape : curves)
    {
      for(const CGAL_bof::Closed_curve_3& c : shape) all.push_back(&c);
      first.push_back(all.size());
    }

    // Stage 6 and 7 as in compute_bof_distance_matrix() with Bof_configuration::library_default().
    const CGAL_bof::Bof_configuration bof = CGAL_bof::Bof_configuration::library_default();
    const CGAL_bof::Keyshape_vocabulary vocabulary = CGAL_bof::build_keyshape_vocabulary(
        all, bp::number_of_keyshapes(bof.keyshapes).size_weight(bof.size_weight).random_seed(0));
    const Eigen::Index K = Eigen::Index(vocabulary.size()), B = Eigen::Index(bof.histogram.number_of_level_bands);
    std::vector<Eigen::VectorXd> histograms;
    for(std::size_t m = 0; m < shapes; ++m)
    {
      std::vector<int> levels;
      for(std::size_t i = first[m]; i < first[m + 1]; ++i) levels.push_back(all[i]->level);
      histograms.push_back(CGAL_bof::bag_of_features_from_features(
          vocabulary.training_features.middleRows(Eigen::Index(first[m]), Eigen::Index(first[m + 1] - first[m])), levels,
          vocabulary, bof.histogram));
    }

    // The shown shapes, their L1 distances and their histograms, keyshapes by decreasing cluster size.
    std::vector<std::size_t> shown;
    for(const std::string& s : show)
      if(std::find(names.begin(), names.end(), s) != names.end()) shown.push_back(std::size_t(std::find(names.begin(), names.end(), s) - names.begin()));
    if(show.empty()) for(std::size_t m = 0; m < std::min<std::size_t>(3, shapes); ++m) shown.push_back(m);
    std::cout << all.size() << " curves of " << shapes << " shapes, " << K << " keyshapes x " << B << " level bands\n";
    for(std::size_t a = 0; a < shown.size(); ++a)
      for(std::size_t b = a + 1; b < shown.size(); ++b)
        std::cout << "L1 distance " << names[shown[a]] << " - " << names[shown[b]] << ": "
                  << (histograms[shown[a]] - histograms[shown[b]]).lpNorm<1>() << '\n';
    if(!svg_prefix.empty())
    {
      std::vector<std::size_t> size(static_cast<std::size_t>(K), 0), order(static_cast<std::size_t>(K));
      for(int w : vocabulary.training_words) ++size[std::size_t(w)];
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
      std::vector<CGAL_bof::Svg_heatmap> maps;
      for(std::size_t m : shown)
      {
        CGAL_bof::Svg_heatmap map{names[m] + " (" + std::to_string(curves[m].size()) + " curves)", Eigen::MatrixXd(B, K)};
        for(Eigen::Index b = 0; b < B; ++b)
          for(Eigen::Index k = 0; k < K; ++k) map.values(b, k) = histograms[m][b * K + Eigen::Index(order[std::size_t(k)])];
        maps.push_back(map);
      }
      CGAL_bof::Svg_heatmap_options opt;
      opt.row_label = "level band";
      opt.column_label = "keyshape";
      opt.value_label = "votes";
      CGAL_bof::write_heatmaps_svg(svg_prefix + "_histograms.svg", maps, opt);
      std::cout << "wrote " << svg_prefix << "_histograms.svg\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
