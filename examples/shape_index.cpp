// The retrieval engine: describe models once, train the methods once, keep the index in a file,
// query it with a model it has never seen, and add a method of your own.
//   shape_index                 (a synthetic collection: 4 classes x 3 poses, one more pose queried)
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

// A method of one's own: the share of the closed curves on each of the 25 levels (nothing to
// train), compared with L1. A real one would learn something in its train function.
struct Curves_per_level : CGAL_bof::Shape_encoder
{
  std::string method() const override { return "curves-per-level"; }
  std::string specification() const override { return "curves-per-level"; }
  CGAL_bof::Vector_metric metric() const override { return CGAL_bof::Vector_metric::L1; }
  std::size_t dimension() const override { return 25; }
  bool needs_curves() const override { return true; }
  std::vector<float> encode(const CGAL_bof::Shape_description& d) const override
  {
    std::vector<float> x(25, 0.f);
    for(const auto& c : d.curves) x[std::size_t(std::clamp(c.level, 1, 25) - 1)] += 1.f / float(d.curves.size());
    return x;
  }
  void write(CGAL_bof::internal::Byte_writer&) const override {} // no trained state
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
    CGAL_bof::Method_entry entry; // registered before an index that uses it is built or loaded
    entry.train = [](const auto&, const std::string&, const CGAL_bof::Training_options&) { return std::make_shared<const Curves_per_level>(); };
    entry.read = [](CGAL_bof::internal::Byte_reader&, std::string&) { return std::make_shared<const Curves_per_level>(); };
    CGAL_bof::Method_registry::instance().add("curves-per-level", entry);

    const std::vector<CGAL_bof::Synthetic_class> classes = {CGAL_bof::Synthetic_class::QUADRUPED, CGAL_bof::Synthetic_class::HUMANOID,
                                                            CGAL_bof::Synthetic_class::PLIERS, CGAL_bof::Synthetic_class::OCTOPUS};
    std::vector<CGAL_bof::Shape_description> models; // describe: once per model
    std::vector<std::string> labels;
    for(auto c : classes)
      for(std::size_t pose = 0; pose < 3; ++pose)
      {
        models.push_back(describe(c, pose));
        labels.push_back(CGAL_bof::synthetic_class_name(c));
      }

    // train and encode: once per collection; then keep the index on disk
    const CGAL_bof::Shape_index built = CGAL_bof::Shape_index::build(models, {"bof", "shapedna", "curves-per-level"}, labels);
    built.save("synthetic.bofidx");
    const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load("synthetic.bofidx");

    // query: a pose the index has never seen
    const CGAL_bof::Shape_description query = describe(CGAL_bof::Synthetic_class::PLIERS, 4);
    for(std::size_t m = 0; m < index.number_of_methods(); ++m)
    {
      std::cout << query.name << ", " << index.encoder(m).specification() << " (" << index.encoder(m).dimension() << " floats):";
      for(const CGAL_bof::Index_match& a : index.query(query, 3, m)) std::cout << "  " << a.name << " " << a.distance;
      std::cout << '\n';
    }
  }
  catch(const std::exception& e) // Invalid_input names the file or model and the reason
  {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
