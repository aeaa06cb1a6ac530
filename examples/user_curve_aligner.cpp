// A method of one's own that replaces one stage of the bag of closed curves: the curve aligner of
// the tangent embedding. Here the curves are aligned by a rotation only (Kabsch on the SRVs, the
// start point and the parametrisation kept as sampled), a cheaper and less invariant choice than
// the library's elastic alignment. The method is registered as "bof-rotation", trained, saved,
// loaded and queried like the library's own, beside the library's bof.
//   user_curve_aligner          (a synthetic collection: 4 classes x 3 poses, one more pose queried)
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <iostream>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

// A model of CurveAligner (CGAL_bof/Curve_distance/Curve_aligner.h).
struct Rotation_only_aligner
{
  void align_to(const CGAL_bof::Srv_matrix& target, const CGAL_bof::Srv_matrix& q, CGAL_bof::Curve_alignment& out,
                CGAL_bof::Elastic_alignment_workspace&) const
  {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(target * q.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1; // a rotation, not a mirror
    out.rotation = svd.matrixU() * d * svd.matrixV().transpose();
    out.aligned_srv = out.rotation * q;
    CGAL_bof::project_to_closed_srv(out.aligned_srv);
    out.inner_product = std::clamp(CGAL_bof::srv_inner_product(target, out.aligned_srv), -1.0, 1.0);
    out.distance = std::acos(out.inner_product);
  }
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
    CGAL_bof::Bof_stages stages; // the library's bof with one stage replaced, under a name of its own
    stages.method = "bof-rotation";
    stages.aligner = CGAL_bof::Curve_aligner(Rotation_only_aligner());
    // "bof-rotation[:key=value...]" trains the library's "bof[:key=value...]" with these stages
    CGAL_bof::register_bof_method(stages, "bof with the curves aligned by a rotation only");

    std::vector<CGAL_bof::Shape_description> models;
    std::vector<std::string> labels;
    for(auto c : {CGAL_bof::Synthetic_class::QUADRUPED, CGAL_bof::Synthetic_class::HUMANOID, CGAL_bof::Synthetic_class::PLIERS,
                  CGAL_bof::Synthetic_class::OCTOPUS})
      for(std::size_t pose = 0; pose < 3; ++pose)
      {
        models.push_back(describe(c, pose));
        labels.push_back(CGAL_bof::synthetic_class_name(c));
      }
    CGAL_bof::Shape_index::build(models, {"bof", "bof-rotation"}, labels).save("user_aligner.bofidx");
    const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load("user_aligner.bofidx");

    const CGAL_bof::Shape_description query = describe(CGAL_bof::Synthetic_class::PLIERS, 4); // never seen
    for(std::size_t m = 0; m < index.number_of_methods(); ++m)
    {
      std::cout << query.name << ", " << index.encoder(m).specification() << ":";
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
