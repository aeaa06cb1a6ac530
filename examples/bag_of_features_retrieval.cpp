// Retrieval with the bag of closed curves on a dataset (stages 0-9). Usage:
//   bag_of_features_retrieval [DATASET_DIR]      (meshes/*.off + a .cla file or classes.csv)
// Without argument: a small synthetic dataset (snakes and pliers, 3 poses each) is generated in a
// temporary folder. Prints NN/FT/ST/E/DCG and the top 3 of the first query.
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  try
  {
    std::string folder = argc > 1 ? argv[1] : "";
    if(folder == "-h" || folder == "--help") { std::cout << "usage: " << argv[0] << " [DATASET_DIR]\n"; return 0; }
    if(folder.empty()) // 2 classes x 3 models, deterministic (seed 1); more models cost more time
    {
      CGAL_bof::Synthetic_dataset_options o;
      o.classes = {CGAL_bof::Synthetic_class::SNAKE, CGAL_bof::Synthetic_class::PLIERS};
      o.models_per_class = 3;
      o.target_number_of_vertices = 1000;
      o.number_of_threads = 0; // all cores
      folder = (std::filesystem::temp_directory_path() / "CGAL_bof_retrieval_example").string();
      CGAL_bof::make_synthetic_dataset(folder, o);
    }
    const CGAL_bof::Dataset dataset = CGAL_bof::read_dataset(folder); // models in .cla order
    std::cout << folder << ": " << dataset.number_of_models() << " models, " << dataset.number_of_classes() << " classes\n";

    // Per model: stage 0 (read, repair, unit area), stage 1 (eigenbasis), stages 2-4 (closed curves).
    std::vector<CGAL_bof::Laplace_beltrami_eigenbasis> bases(dataset.number_of_models());
    std::vector<std::vector<CGAL_bof::Closed_curve_3>> curves(dataset.number_of_models());
    for(std::size_t i = 0; i < dataset.number_of_models(); ++i)
    {
      Mesh mesh;
      CGAL_bof::read_triangle_mesh(dataset.models[i].mesh_file, mesh);
      bases[i] = CGAL_bof::compute_laplace_beltrami_eigenbasis(mesh, bp::number_of_eigenpairs(100));
      CGAL_bof::extract_shape_curves(mesh, bases[i], std::back_inserter(curves[i]));
      std::cout << "  " << dataset.models[i].name << ": " << num_vertices(mesh) << " vertices, " << curves[i].size() << " curves\n";
    }

    // Stages 6-8: keyshape vocabulary, histograms, distance matrix (the library's default configuration).
    std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> basis_pointers;
    for(const auto& b : bases) basis_pointers.push_back(&b);
    const Eigen::MatrixXd D = CGAL_bof::compute_bof_distance_matrix(
        curves, basis_pointers, CGAL_bof::Bof_configuration::library_default(), bp::random_seed(0));

    // Stage 9: scores under the PSB convention (the query is excluded from its own ranking).
    const std::vector<std::string> labels = dataset.class_labels();
    const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
    std::cout << "NN " << s.nn << "  FT " << s.ft << "  ST " << s.st << "  E " << s.e << "  DCG " << s.dcg << '\n';

    std::vector<std::size_t> order(labels.size() - 1); // the first query's ranking (itself excluded)
    std::iota(order.begin(), order.end(), 1);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return D(0, a) < D(0, b); });
    std::cout << "query " << dataset.models[0].name << " (" << labels[0] << "), top 3:\n";
    for(std::size_t r = 0; r < 3 && r < order.size(); ++r)
      std::cout << "  " << r + 1 << ". " << dataset.models[order[r]].name << " (" << labels[order[r]] << "), distance "
                << D(0, order[r]) << '\n';
  }
  catch(const std::exception& e) // CGAL_bof::Invalid_input names the folder or file and the reason
  {
    std::cerr << "error: " << e.what() << "\nusage: " << argv[0] << " [DATASET_DIR]\n";
    return 1;
  }
  return 0;
}
