// A method of one's own that replaces the quantiser of the bag of closed curves: instead of
// counting which of K words each curve is near, a VLAD vector (Jégou et al., CVPR 2010) sums per
// word the residuals of the curves nearest to it, then takes a signed square root and normalises
// to unit L2 norm. The words are the library's (Keyshape_quantizer), the HKS half and the fusion
// bof's. Registered as "bof-vlad", trained, saved, loaded and queried beside the library's bof.
//   user_curve_quantizer          (a synthetic collection: 4 classes x 3 poses, one more pose queried)
#include <CGAL_bof/Bag_of_features/Curve_quantizer.h>
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

// A model of CurveQuantizer (CGAL_bof/Bag_of_features/Curve_quantizer.h).
struct Vlad_quantizer
{
  CGAL_bof::Keyshape_quantizer words; // the K words; VLAD keeps the residuals to them
  const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>& centers() const { return words.words().centers; }

  void train(const CGAL_bof::Curve_coordinates& x, const std::vector<int>& levels, const CGAL_bof::Quantizer_training& how)
  {
    words.train(x, levels, how);
  }
  std::size_t dimension() const { return std::size_t(centers().size()); }
  Eigen::VectorXd histogram(const CGAL_bof::Curve_coordinates& x, const std::vector<int>&) const
  {
    const Eigen::Index d = centers().cols();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(centers().size());
    for(Eigen::Index i = 0; i < x.rows(); ++i)
    {
      Eigen::Index k = 0;
      (centers().rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&k);
      v.segment(k * d, d) += (x.row(i) - centers().row(k)).transpose();
    }
    v = v.array().sign() * v.array().abs().sqrt();
    return v.norm() > 0 ? Eigen::VectorXd(v / v.norm()) : v;
  }
  void write(std::ostream& out) const { words.write(out); }
  void read(std::istream& in) { words.read(in); }
};

CGAL_bof::Shape_description describe(CGAL_bof::Synthetic_class c, std::size_t pose)
{
  Mesh mesh;
  CGAL_bof::make_synthetic_model(c, pose, 1, mesh);
  CGAL_bof::prepare_triangle_mesh(mesh);
  return CGAL_bof::describe_shape(mesh, CGAL_bof::synthetic_class_name(c) + std::to_string(pose));
}

int main()
{
  try
  {
    CGAL_bof::Bof_stages stages; // the library's bof with its quantiser replaced, under a name of its own
    stages.method = "bof-vlad";
    stages.quantizer = CGAL_bof::Curve_quantizer(Vlad_quantizer());
    // "bof-vlad[:key=value...]" trains the library's "bof[:key=value...]" with these stages
    CGAL_bof::register_bof_method(stages, "bof with VLAD vectors of the curves instead of word counts");

    std::vector<CGAL_bof::Shape_description> models;
    std::vector<std::string> labels;
    for(auto c : {CGAL_bof::Synthetic_class::QUADRUPED, CGAL_bof::Synthetic_class::HUMANOID, CGAL_bof::Synthetic_class::PLIERS,
                  CGAL_bof::Synthetic_class::OCTOPUS})
      for(std::size_t pose = 0; pose < 3; ++pose)
      {
        models.push_back(describe(c, pose));
        labels.push_back(CGAL_bof::synthetic_class_name(c));
      }
    CGAL_bof::Shape_index::build(models, {"bof", "bof-vlad:k=8"}, labels).save("user_quantizer.bofidx");
    const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load("user_quantizer.bofidx");

    const CGAL_bof::Shape_description query = describe(CGAL_bof::Synthetic_class::PLIERS, 4); // never seen
    for(std::size_t m = 0; m < index.number_of_methods(); ++m)
    {
      std::cout << query.name << ", " << index.encoder(m).specification() << " (" << index.encoder(m).dimension() << " values):";
      for(const CGAL_bof::Index_match& a : index.query(query, 3, m)) std::cout << "  " << a.name << " (" << a.label << ") " << a.distance;
      std::cout << '\n';
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
