// Baseline ShapeDNA: the beginning of the Laplace-Beltrami spectrum of meshes. Usage:
//   shapedna_spectra [--class NAME mesh1.off mesh2.off ...]... [--svg PREFIX]
// Without meshes: 3 synthetic classes (humanoids, octopuses, pliers) x 3 models. Prints the first
// entries of every descriptor (compute_shapedna() with its defaults: the 50 eigenvalues after the
// zero one, of the unit-area mesh, each divided by its index) and the mean ShapeDNA distance within
// and between the classes. With --svg, also PREFIX_shapedna.svg: the descriptors as line plots,
// one colour per class.
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/IO/write_line_plot_svg.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  std::vector<std::string> files, classes, names; // a class per file
  std::string svg_prefix, current = "meshes";
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--svg" && i + 1 < argc) svg_prefix = argv[++i];
    else if(a == "--class" && i + 1 < argc) current = argv[++i];
    else files.push_back(a), classes.push_back(current);
  }
  try
  {
    const CGAL_bof::Synthetic_class synthetic[] = {CGAL_bof::Synthetic_class::HUMANOID, CGAL_bof::Synthetic_class::OCTOPUS,
                                                   CGAL_bof::Synthetic_class::PLIERS};
    if(files.empty()) classes = {"humanoid", "humanoid", "humanoid", "octopus", "octopus", "octopus", "pliers", "pliers", "pliers"};
    std::vector<Eigen::VectorXd> descriptors;
    for(std::size_t i = 0; i < classes.size(); ++i)
    {
      Mesh mesh;
      if(!files.empty()) CGAL_bof::read_triangle_mesh(files[i], mesh);
      else
      {
        CGAL_bof::make_synthetic_model(synthetic[i / 3], i % 3, 1, mesh, bp::target_number_of_vertices(1000));
        CGAL_bof::prepare_triangle_mesh(mesh);
      }
      // 51 eigenpairs: the zero eigenvalue and the 50 of the descriptor.
      const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(mesh, bp::number_of_eigenpairs(51));
      descriptors.push_back(CGAL_bof::compute_shapedna(basis));
      names.push_back(files.empty() ? classes[i] + ' ' + std::to_string(i % 3) : std::filesystem::path(files[i]).stem().string());
      std::cout << names.back() << " (" << classes[i] << "):";
      for(Eigen::Index k = 0; k < 5; ++k) std::cout << ' ' << descriptors.back()[k];
      std::cout << " ...\n";
    }
    double within = 0, between = 0;
    std::size_t n_within = 0, n_between = 0;
    for(std::size_t a = 0; a < descriptors.size(); ++a)
      for(std::size_t b = a + 1; b < descriptors.size(); ++b)
      {
        const double d = CGAL_bof::Shapedna_distance()(descriptors[a], descriptors[b]);
        (classes[a] == classes[b] ? within : between) += d;
        ++(classes[a] == classes[b] ? n_within : n_between);
      }
    std::cout << "mean ShapeDNA distance within classes " << within / double(std::max<std::size_t>(1, n_within))
              << ", between classes " << between / double(std::max<std::size_t>(1, n_between)) << '\n';
    if(!svg_prefix.empty())
    {
      const Eigen::Vector3d palette[] = {{0.0, 0.45, 0.70}, {0.84, 0.37, 0.0}, {0.0, 0.62, 0.45}, {0.8, 0.47, 0.65}, {0.9, 0.62, 0.0}};
      std::vector<std::string> seen;
      std::vector<CGAL_bof::Svg_line_series> series;
      for(std::size_t i = 0; i < descriptors.size(); ++i)
      {
        if(std::find(seen.begin(), seen.end(), classes[i]) == seen.end()) seen.push_back(classes[i]);
        CGAL_bof::Svg_line_series s;
        for(Eigen::Index k = 0; k < descriptors[i].size(); ++k) s.x.push_back(double(k + 2)), s.y.push_back(descriptors[i][k]);
        s.label = classes[i];
        s.color = palette[std::size_t(std::find(seen.begin(), seen.end(), classes[i]) - seen.begin()) % 5];
        series.push_back(s);
      }
      CGAL_bof::Svg_line_plot_options opt;
      opt.x_label = "eigenvalue index i";
      opt.y_label = "ShapeDNA entry: area \u00d7 \u03bb_i / i";
      CGAL_bof::write_line_plot_svg(svg_prefix + "_shapedna.svg", series, opt);
      std::cout << "wrote " << svg_prefix << "_shapedna.svg\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
