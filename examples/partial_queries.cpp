// Partial queries (the seed paper's section 7): remove 20% of a model's area around an extremity
// and compare the closed curves of the partial model with those of the complete one.
//   partial_queries [mesh.off|-] [OUT.off]    (defaults: a synthetic humanoid, "partial_query.off")
// Writes the partial model as OFF, prints the number of curves per level of both models and their
// HKS bag-of-features distance without and with the search over the time scale, then with the cut
// closed by fill_holes().
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Datasets/make_partial_model.h>
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Preparation/fill_holes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <iomanip>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace bp = CGAL_bof::parameters;

int main(int argc, char** argv)
{
  if(argc > 3 || (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")))
  {
    std::cerr << "usage: " << argv[0] << " [mesh.off|-] [OUT.off]\n"
              << "  removes 20% of the area around an extremity of the mesh (default, or '-': a synthetic\n"
              << "  humanoid), writes the partial model to OUT.off (default partial_query.off) and prints\n"
              << "  the number of closed curves per level of the complete and the partial model\n";
    return argc > 3 ? 1 : 0;
  }
  const std::string out_file = argc > 2 ? argv[2] : "partial_query.off";
  try
  {
    Mesh complete;
    if(argc > 1 && std::string(argv[1]) != "-")
      CGAL_bof::read_triangle_mesh(argv[1], complete); // stage 0: repaired, one component, unit area
    else
    {
      CGAL_bof::make_synthetic_model(CGAL_bof::Synthetic_class::HUMANOID, 0, 1, complete);
      CGAL_bof::prepare_triangle_mesh(complete);
    }

    // The complete model's curves; its eigenbasis is kept to choose the extremity of the ball.
    CGAL_bof::Laplace_beltrami_eigenbasis basis;
    CGAL_bof::Level_curve_statistics complete_stats;
    std::vector<CGAL_bof::Closed_curve_3> complete_curves;
    CGAL_bof::extract_shape_curves(complete, std::back_inserter(complete_curves),
                                   bp::eigenbasis_output(&basis).curve_statistics(&complete_stats));

    // 20% of the area removed in a geodesic ball around a feature point chosen by the seed.
    // (Other modes: Partial_mode::PLANE, Partial_mode::GROW; bp::ball_distance(DIFFUSION).)
    Mesh partial;
    const CGAL_bof::Partial_model_report report = CGAL_bof::make_partial_model(
        complete, CGAL_bof::Partial_mode::BALL, 0.2, partial, bp::random_seed(1u).eigenbasis(&basis));
    std::cout << report.summary() << '\n';
    if(!CGAL::IO::write_OFF(out_file, partial, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write " + out_file);
    std::cout << "wrote " << out_file << '\n';

    // The partial model's curves: the loops that reach the boundary are dropped.
    CGAL_bof::Level_curve_statistics partial_stats;
    std::vector<CGAL_bof::Closed_curve_3> partial_curves;
    CGAL_bof::Laplace_beltrami_eigenbasis partial_basis;
    CGAL_bof::extract_shape_curves(partial, std::back_inserter(partial_curves),
                                   bp::curve_statistics(&partial_stats).eigenbasis_output(&partial_basis));

    std::cout << "level  complete  partial\n";
    for(std::size_t l = 0; l < complete_stats.levels; ++l)
      std::cout << std::setw(5) << l + 1 << std::setw(10) << complete_stats.curves_per_level[l] << std::setw(9)
                << partial_stats.curves_per_level[l] << '\n';
    std::cout << "total" << std::setw(10) << complete_curves.size() << std::setw(9) << partial_curves.size() << "  ("
              << partial_stats.open_loops_dropped << " open loops dropped on the partial model)\n";

    // Both eigenbases are of unit-area meshes: the partial model is enlarged by 1/sqrt(0.8), its heat
    // kernel signatures are the complete model's at earlier times. The search over the time scale
    // (up to 1.5) compares them at matching times.
    const std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bases = {&basis, &partial_basis};
    const CGAL_bof::Hks_vocabulary vocabulary = CGAL_bof::build_hks_vocabulary(bases, bp::number_of_words(16));
    const double plain = CGAL_bof::compute_hks_distance_matrix(bases, vocabulary)(0, 1);
    const double searched = CGAL_bof::compute_hks_distance_matrix(bases, vocabulary, bp::time_scale_range(1.5))(0, 1);
    std::cout << "HKS bag-of-features distance (L1, 0..2): " << plain << ", with the time-scale search " << searched << '\n';

    // The Laplacian of the cut mesh has Neumann conditions at the cut; closing the cut with a faired
    // patch (stage 0 option) gives signatures closer to the complete model's. The curves above stay
    // those of the cut mesh, whose boundary the mapping function treats as an extremity.
    Mesh closed = partial;
    const CGAL_bof::Hole_filling_report filling = CGAL_bof::fill_holes(closed);
    CGAL_bof::prepare_triangle_mesh(closed);
    const CGAL_bof::Laplace_beltrami_eigenbasis closed_basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(closed);
    const std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> filled = {&basis, &closed_basis};
    std::cout << "cut filled: " << filling.summary() << "; HKS distance " << CGAL_bof::compute_hks_distance_matrix(filled, vocabulary)(0, 1)
              << ", with the time-scale search " << CGAL_bof::compute_hks_distance_matrix(filled, vocabulary, bp::time_scale_range(1.5))(0, 1)
              << '\n';
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
