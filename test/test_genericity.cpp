// The pipeline is generic over FaceGraph models: the same results on CGAL::Surface_mesh,
// CGAL::Surface_mesh with an external vertex point map, and CGAL::Polyhedron_3 (with and
// without vertex ids).
#include <CGAL_bof/Level_curves/extract_shape_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

#include "test_meshes.h"

#include <map>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron_with_id;

namespace {

// A shape with limbs, so that every stage has work to do.
bof_test::Soup test_shape()
{
  bof_test::Soup s = bof_test::icosphere(3);
  const double dirs[4][3] = {{1, 0, 0}, {-0.6, 0.8, 0}, {0, -0.6, -0.8}, {0, 0, 1}};
  for(auto& p : s.points)
  {
    double r = 1;
    for(int k = 0; k < 4; ++k)
    {
      const double c = p[0] * dirs[k][0] + p[1] * dirs[k][1] + p[2] * dirs[k][2];
      if(c > 0.9) r += (1.5 + 0.3 * k) * std::pow((c - 0.9) / 0.1, 0.5);
    }
    for(double& x : p) x *= r;
  }
  return s;
}

struct Result
{
  Eigen::VectorXd eigenvalues;
  std::vector<double> mapping; // by vertex row
  std::map<int, std::vector<double>> lengths_per_level;
  std::size_t features = 0;
};

template <class Mesh, class NP>
Result run(const Mesh& tm, const NP& np)
{
  Result r;
  CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, np.number_of_eigenpairs(60));
  r.eigenvalues = basis.eigenvalues();
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> fp;
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double> f;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::extract_shape_curves(tm, basis, std::back_inserter(curves),
                                 np.feature_points_output(std::back_inserter(fp)).vertex_mapping_map(boost::make_assoc_property_map(f)));
  r.features = fp.size();
  r.mapping.assign(vertices(tm).size(), 0);
  for(auto v : vertices(tm)) r.mapping[get(vim, v)] = f[v];
  for(const auto& c : curves) r.lengths_per_level[c.level].push_back(c.length);
  return r;
}

void expect_same(const Result& a, const Result& b, const char* what)
{
  ASSERT_EQ(a.eigenvalues.size(), b.eigenvalues.size()) << what;
  for(Eigen::Index i = 1; i < a.eigenvalues.size(); ++i)
    EXPECT_NEAR(a.eigenvalues[i], b.eigenvalues[i], 1e-9 * a.eigenvalues[i]) << what;
  EXPECT_EQ(a.features, b.features) << what;
  ASSERT_EQ(a.mapping.size(), b.mapping.size()) << what;
  for(std::size_t i = 0; i < a.mapping.size(); ++i) EXPECT_NEAR(a.mapping[i], b.mapping[i], 1e-9) << what;
  ASSERT_EQ(a.lengths_per_level.size(), b.lengths_per_level.size()) << what;
  for(const auto& [level, la] : a.lengths_per_level)
  {
    auto it = b.lengths_per_level.find(level);
    ASSERT_NE(it, b.lengths_per_level.end()) << what;
    std::vector<double> x = la, y = it->second;
    ASSERT_EQ(x.size(), y.size()) << what << " level " << level;
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    for(std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-6 * x[i]) << what << " level " << level;
  }
}

} // namespace

TEST(Genericity, SurfaceMeshPolyhedronAndExternalPointMapGiveTheSameCurves)
{
  const bof_test::Soup s = test_shape();
  const Surface_mesh sm = bof_test::to_mesh<Surface_mesh>(s);
  const Result ref = run(sm, bp::number_of_levels(25));
  EXPECT_GE(ref.features, 4u);
  EXPECT_GT(ref.lengths_per_level.size(), 12u);

  // Surface_mesh whose own points are garbage, with the true points in an external map.
  Surface_mesh wrong = sm;
  auto ext = wrong.add_property_map<Surface_mesh::Vertex_index, K::Point_3>("v:true_point").first;
  for(auto v : vertices(wrong))
  {
    ext[v] = wrong.point(v);
    wrong.point(v) = K::Point_3(0, 0, 0);
  }
  expect_same(ref, run(wrong, bp::number_of_levels(25).vertex_point_map(ext)), "external vertex point map");

  const Polyhedron poly = bof_test::to_mesh<Polyhedron>(s);
  expect_same(ref, run(poly, bp::number_of_levels(25)), "Polyhedron_3");

  Polyhedron_with_id pid = bof_test::to_mesh<Polyhedron_with_id>(s);
  CGAL::set_halfedgeds_items_id(pid);
  expect_same(ref, run(pid, bp::number_of_levels(25)), "Polyhedron_3 with ids");
}

TEST(Genericity, PreparationWorksOnPolyhedron)
{
  bof_test::Soup s = bof_test::transformed(bof_test::icosphere(2), 0.2, {0, 1, 0}, 3.0, {1, 1, 1});
  const std::size_t offset = s.points.size();
  const bof_test::Soup small = bof_test::transformed(bof_test::icosphere(1), 0, {0, 0, 1}, 0.1, {9, 0, 0});
  for(const auto& p : small.points) s.points.push_back(p);
  for(const auto& t : small.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  Polyhedron poly = bof_test::to_mesh<Polyhedron>(s);
  const auto r = CGAL_bof::prepare_triangle_mesh(poly);
  EXPECT_EQ(r.components_dropped, 1u);
  EXPECT_EQ(vertices(poly).size(), 162u);
  double area = 0;
  for(auto f : faces(poly)) area += CGAL_bof::internal::face_area(f, poly, get(CGAL::vertex_point, poly));
  EXPECT_NEAR(area, 1.0, 1e-12);
}
