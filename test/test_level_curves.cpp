// Stages 2-4: feature points, mapping function, closed level curves.
#include <CGAL_bof/Level_curves/extract_shape_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"

#include <cmath>
#include <limits>
#include <set>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

namespace {

const double pi = 3.14159265358979323846;

// Curves of the function f(p) = dot(p, axis) at the given levels.
std::vector<CGAL_bof::Closed_curve_3> height_curves(Mesh& tm, const std::array<double, 3>& axis,
                                                    const std::vector<double>& levels,
                                                    CGAL_bof::Level_curve_statistics* st = nullptr)
{
  auto f = tm.add_property_map<vertex_descriptor, double>("v:f", 0).first;
  for(auto v : vertices(tm))
  {
    const auto& p = tm.point(v);
    f[v] = p.x() * axis[0] + p.y() * axis[1] + p.z() * axis[2];
  }
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::Marching_triangles_extractor extractor(bp::keep_surface_locations(true));
  extractor(tm, f, levels, std::back_inserter(curves), bp::curve_statistics(st));
  return curves;
}

} // namespace

TEST(LevelCurves, HeightLevelsOfASphereAreCircles)
{
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::icosphere(4));
  const std::vector<double> levels = {-0.8, -0.31, 0.123, 0.5, 0.77};
  CGAL_bof::Level_curve_statistics st;
  const auto curves = height_curves(tm, {0, 0, 1}, levels, &st);
  ASSERT_EQ(curves.size(), levels.size());
  EXPECT_EQ(st.open_loops_dropped, 0u);
  for(const auto& c : curves)
  {
    const double r = std::sqrt(1 - c.level_value * c.level_value);
    EXPECT_NEAR(c.length / (2 * pi), r, 0.01 * r) << "level " << c.level_value;
    EXPECT_NEAR(c.centroid[2], c.level_value, 1e-3);
    // unit length, centred, equidistant samples on a circle of radius 1/(2 pi)
    EXPECT_EQ(c.size(), 100u);
    EXPECT_LT(c.samples().rowwise().mean().norm(), 1e-12);
    for(std::size_t i = 0; i < c.size(); ++i)
      EXPECT_NEAR(c.sample(i).norm(), 1 / (2 * pi), 0.01 / (2 * pi));
  }
}

TEST(LevelCurves, CurvesAreClosedAndKeepTheHigherSideOnTheLeft)
{
  // Rotated, perturbed sphere; f = height along a tilted axis; outward normals.
  const std::array<double, 3> axis = {0.48, -0.6, 0.64};
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(4), 0.01, 3));
  const auto curves = height_curves(tm, axis, {-0.5, 0.0, 0.6});
  ASSERT_EQ(curves.size(), 3u);
  const Eigen::Vector3d a(axis[0], axis[1], axis[2]);
  for(const auto& c : curves)
  {
    const Eigen::Vector3d centre(c.centroid[0], c.centroid[1], c.centroid[2]);
    std::size_t good = 0;
    double max_step = 0, mean_step = 0;
    for(std::size_t i = 0; i < c.size(); ++i)
    {
      const Eigen::Vector3d p = c.sample(i) * c.length + centre; // back to mesh units
      const Eigen::Vector3d d = c.sample((i + 1) % c.size()) - c.sample(i);
      const Eigen::Vector3d normal = p.normalized();
      if(normal.cross(d).dot(a) > 0) ++good;
      max_step = std::max(max_step, d.norm());
      mean_step += d.norm() / double(c.size());
    }
    EXPECT_EQ(good, c.size()) << "level " << c.level_value;
    EXPECT_LT(max_step, 2 * mean_step); // closed: the wrap-around step is an ordinary step
  }
}

TEST(LevelCurves, SampleLocationsReproduceTheSamples)
{
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.05, 9));
  const auto curves = height_curves(tm, {0, 1, 0}, {0.2});
  ASSERT_EQ(curves.size(), 1u);
  const auto& c = curves[0];
  ASSERT_EQ(c.locations.size(), c.size());
  std::vector<Eigen::Vector3d> pts;
  for(auto v : vertices(tm)) pts.emplace_back(tm.point(v).x(), tm.point(v).y(), tm.point(v).z());
  const Eigen::Vector3d centre(c.centroid[0], c.centroid[1], c.centroid[2]);
  Eigen::Matrix<double, 3, Eigen::Dynamic> raw(3, c.size());
  for(std::size_t i = 0; i < c.size(); ++i)
  {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double wsum = 0;
    for(int k = 0; k < 3; ++k)
    {
      p += c.locations[i].weights[k] * pts[c.locations[i].vertices[k]];
      wsum += c.locations[i].weights[k];
      EXPECT_GE(c.locations[i].weights[k], -1e-12);
    }
    EXPECT_NEAR(wsum, 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 0.2, 1e-9); // on the level set (f is linear in each face)
    raw.col(i) = p;
  }
  // The normalised samples are the raw samples centred and scaled.
  const Eigen::Vector3d mean = raw.rowwise().mean();
  raw.colwise() -= mean;
  raw /= CGAL_bof::internal::closed_polyline_length(raw);
  EXPECT_LT((raw - c.samples()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LevelCurves, TorusCutThroughItsHoleGivesTwoLoops)
{
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::torus(2.0, 0.7, 60, 30));
  CGAL_bof::Level_curve_statistics st;
  const auto curves = height_curves(tm, {1, 0, 0}, {0.013, 2.5}, &st);
  ASSERT_EQ(st.curves_per_level.size(), 2u);
  EXPECT_EQ(st.curves_per_level[0], 2u); // plane x = c through the hole: two circles
  EXPECT_EQ(st.curves_per_level[1], 1u); // plane beyond the hole: one loop around the tube
  for(const auto& c : curves)
    if(c.level == 1) EXPECT_NEAR(c.length, 2 * pi * 0.7, 0.02 * 2 * pi * 0.7);
}

TEST(LevelCurves, ExactIsoValueAtVerticesGivesNoDuplicatedAndNoMissingPoint)
{
  // The icosphere has vertices exactly on z = 0; cut it there.
  const bof_test::Soup s = bof_test::icosphere(3);
  Mesh tm = bof_test::to_mesh<Mesh>(s);
  std::size_t on_level = 0;
  for(const auto& p : s.points)
    if(p[2] == 0.0) ++on_level;
  ASSERT_GT(on_level, 0u);
  // Expected distinct crossing positions: vertices at z = 0 with a neighbour above, plus
  // interior crossings of edges going strictly from below to above.
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(const auto& t : s.triangles)
    for(int k = 0; k < 3; ++k) edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  std::set<std::size_t> touched;
  std::size_t interior = 0;
  for(const auto& e : edges)
  {
    const double za = s.points[e.first][2], zb = s.points[e.second][2];
    if((za > 0) == (zb > 0)) continue;
    if(za == 0) touched.insert(e.first);
    else if(zb == 0) touched.insert(e.second);
    else ++interior;
  }
  CGAL_bof::Level_curve_statistics st;
  const auto curves = height_curves(tm, {0, 0, 1}, {0.0}, &st);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].original_size, touched.size() + interior);
  EXPECT_NEAR(curves[0].length, 2 * pi, 0.01 * 2 * pi);
}

TEST(LevelCurves, FullyIsoValuedRegionProducesNoSpuriousCurve)
{
  // f = max(0, z): the whole south half is exactly at the level 0, so it is "below" and no curve
  // lies inside it; the level-0 curve runs along the rim of the flat region, through the vertices
  // at f = 0 that have a neighbour with f > 0, each exactly once.
  const bof_test::Soup s = bof_test::icosphere(3);
  Mesh tm = bof_test::to_mesh<Mesh>(s);
  auto f = tm.add_property_map<vertex_descriptor, double>("v:g", 0).first;
  for(auto v : vertices(tm)) f[v] = std::max(0.0, tm.point(v).z());
  std::set<std::size_t> rim;
  for(const auto& t : s.triangles)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      if(s.points[a][2] <= 0 && s.points[b][2] > 0) rim.insert(a);
      if(s.points[b][2] <= 0 && s.points[a][2] > 0) rim.insert(b);
    }
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::Marching_triangles_extractor()(tm, f, std::vector<double>{0.0, 0.5}, std::back_inserter(curves));
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].level, 1);
  EXPECT_EQ(curves[0].original_size, rim.size());
  EXPECT_EQ(curves[1].level, 2);
}

TEST(LevelCurves, SphereWithACapRemovedDropsTheOpenLoopsOnly)
{
  bof_test::Soup s = bof_test::icosphere(4);
  std::vector<std::array<std::size_t, 3>> kept;
  for(const auto& t : s.triangles)
    if(s.points[t[0]][2] + s.points[t[1]][2] + s.points[t[2]][2] < 3 * 0.7) kept.push_back(t);
  s.triangles = kept;
  Mesh tm = bof_test::to_mesh<Mesh>(s);
  ASSERT_FALSE(CGAL::is_closed(tm));
  CGAL_bof::Level_curve_statistics st;
  // x = 0 is a great circle through the hole: open; x = 0.9 stays away from the cap: closed.
  const auto curves = height_curves(tm, {1, 0, 0}, {0.0, 0.9}, &st);
  EXPECT_EQ(st.curves_per_level[0], 0u);
  EXPECT_GE(st.open_loops_dropped, 1u);
  EXPECT_EQ(st.curves_per_level[1], 1u);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].level, 2);
}

// Finite coordinates of size 1e200: the area overflows, and without a check every loop would be
// dropped as "tiny" (its length below inf) — an empty result that looks valid. It is an error
// naming the stage and the quantity instead. (With a finite area no curve length can overflow,
// which is why the checks of the lengths and samples cannot be reached from a finite input.)
TEST(LevelCurves, MeshWhoseAreaOverflowsIsAnErrorNotAnEmptyResult)
{
  bof_test::Soup s = bof_test::icosphere(3);
  for(auto& p : s.points)
    for(double& x : p) x *= 1e200;
  Mesh tm = bof_test::to_mesh<Mesh>(s);
  auto f = tm.add_property_map<vertex_descriptor, double>("v:h", 0).first;
  for(auto v : vertices(tm)) f[v] = tm.point(v).z() / 1e200;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::Marching_triangles_extractor()(tm, f, std::vector<double>{0.0, 0.5}, std::back_inserter(curves)); },
      // The value is +inf or NaN depending on whether the compiler contracts the cross
      // product into FMAs (-march): the message names the cause, not the value.
      {"level curves", "area of the mesh", "coordinates too large"});
  EXPECT_TRUE(curves.empty());
}

TEST(FeaturePoints, LandOnTheLimbTipsOfAJack)
{
  const bof_test::Soup s = bof_test::jack();
  const Mesh tm = bof_test::to_mesh<Mesh>(s);
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  std::vector<vertex_descriptor> fp;
  CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
  EXPECT_GE(fp.size(), 6u);
  EXPECT_LE(fp.size(), 8u);
  // Tip of limb k: the vertex farthest along its direction; a feature point within 3 rings.
  const double dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto arrays = CGAL_bof::internal::make_mesh_arrays(tm, CGAL::parameters::default_values());
  const CGAL_bof::internal::Mesh_topology topo(arrays);
  std::vector<char> mark(arrays.number_of_vertices(), 0);
  std::vector<int> hood;
  for(int k = 0; k < 6; ++k)
  {
    std::size_t tip = 0;
    double best = -1e9;
    for(std::size_t v = 0; v < s.points.size(); ++v)
    {
      const double c = s.points[v][0] * dirs[k][0] + s.points[v][1] * dirs[k][1] + s.points[v][2] * dirs[k][2];
      if(c > best) { best = c; tip = v; }
    }
    topo.ring_neighbourhood(tip, 3, hood, mark);
    bool found = false;
    for(vertex_descriptor v : fp)
      for(int h : hood) found = found || std::size_t(h) == std::size_t(v.idx());
    EXPECT_TRUE(found) << "no feature point near the tip of limb " << k;
  }
}

TEST(MappingFunction, IsZeroAtFeaturePointsOneAtTheSourceAndInvariantToRigidMotionAndScale)
{
  const bof_test::Soup s = bof_test::jack();
  const Mesh a = bof_test::to_mesh<Mesh>(s);
  const Mesh b = bof_test::to_mesh<Mesh>(bof_test::transformed(s, 2.0, {1, -1, 0.5}, 13.0, {-4, 2, 9}));
  std::vector<double> fa(num_vertices(a)), fb(num_vertices(b));
  std::vector<vertex_descriptor> fpa, fpb;
  vertex_descriptor sa, sb;
  std::vector<CGAL_bof::Closed_curve_3> ca, cb;
  CGAL_bof::extract_shape_curves(a, std::back_inserter(ca),
                                 bp::vertex_mapping_map(boost::make_iterator_property_map(fa.begin(), get(CGAL::vertex_index, a)))
                                     .feature_points_output(std::back_inserter(fpa)).source_vertex_output(&sa));
  CGAL_bof::extract_shape_curves(b, std::back_inserter(cb),
                                 bp::vertex_mapping_map(boost::make_iterator_property_map(fb.begin(), get(CGAL::vertex_index, b)))
                                     .feature_points_output(std::back_inserter(fpb)).source_vertex_output(&sb));
  ASSERT_EQ(fpa.size(), fpb.size());
  EXPECT_EQ(sa, sb);
  EXPECT_DOUBLE_EQ(fa[sa.idx()], 1.0);
  for(auto v : fpa) EXPECT_DOUBLE_EQ(fa[v.idx()], 0.0);
  double worst = 0;
  for(std::size_t i = 0; i < fa.size(); ++i) worst = std::max(worst, std::abs(fa[i] - fb[i]));
  EXPECT_LT(worst, 1e-9);
  // The source (centre of the jack) is far from every tip: F in [0, 1] everywhere.
  EXPECT_GE(*std::min_element(fa.begin(), fa.end()), 0.0);
  ASSERT_EQ(ca.size(), cb.size());
  for(std::size_t i = 0; i < ca.size(); ++i)
  {
    EXPECT_EQ(ca[i].level, cb[i].level);
    EXPECT_NEAR(ca[i].length * 13.0, cb[i].length, 1e-6 * cb[i].length);
  }
}

TEST(MappingFunction, LiteralMaximumPutsTheSourceOnAnExtremity)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  std::vector<vertex_descriptor> fp;
  CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
  std::vector<double> fmin(num_vertices(tm)), fmax(num_vertices(tm));
  auto vim = get(CGAL::vertex_index, tm);
  const auto smin = CGAL_bof::compute_mapping_function(tm, basis, fp, boost::make_iterator_property_map(fmin.begin(), vim));
  const auto smax = CGAL_bof::compute_mapping_function(
      tm, basis, fp, boost::make_iterator_property_map(fmax.begin(), vim),
      bp::mapping_aggregation(CGAL_bof::Mapping_aggregation::MAXIMUM));
  const double rmin = std::sqrt(tm.point(smin).x() * tm.point(smin).x() + tm.point(smin).y() * tm.point(smin).y() +
                                tm.point(smin).z() * tm.point(smin).z());
  const double rmax = std::sqrt(tm.point(smax).x() * tm.point(smax).x() + tm.point(smax).y() * tm.point(smax).y() +
                                tm.point(smax).z() * tm.point(smax).z());
  EXPECT_LT(rmin, 1.2);  // on the body
  EXPECT_GT(rmax, 1.8);  // on a limb
  EXPECT_GT(*std::min_element(fmax.begin(), fmax.end()), 0.3); // most low levels are empty
}

TEST(MappingFunction, ConstantFunctionIsAClearError)
{
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3), 0.05, 1));
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(30));
  std::vector<vertex_descriptor> all(vertices(tm).begin(), vertices(tm).end());
  std::vector<double> f(num_vertices(tm));
  EXPECT_THROW(CGAL_bof::compute_mapping_function(tm, basis, all,
                                                  boost::make_iterator_property_map(f.begin(), get(CGAL::vertex_index, tm))),
               CGAL_bof::Invalid_input);
  // A constant function has no level curve.
  auto g = tm.add_property_map<vertex_descriptor, double>("v:c", 0.5).first;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::extract_level_curves(tm, g, std::back_inserter(curves));
  EXPECT_TRUE(curves.empty());
}

namespace {

// `b` with its eigenvector entry (r, c) replaced by x.
CGAL_bof::Laplace_beltrami_eigenbasis with_eigenvector_entry(const CGAL_bof::Laplace_beltrami_eigenbasis& b, Eigen::Index r,
                                                             Eigen::Index c, double x)
{
  Eigen::MatrixXd vectors = b.eigenvectors();
  vectors(r, c) = x;
  return CGAL_bof::Laplace_beltrami_eigenbasis(b.eigenvalues(), vectors, b.mass(), b.length_scale());
}

} // namespace

TEST(FeaturePoints, NanInTheEigenbasisIsAnErrorNotWrongFeaturePoints)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(30));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(auto rule : {CGAL_bof::Extremum_rule::DIFFUSION_DISTANCE_MAXIMUM, CGAL_bof::Extremum_rule::HEAT_KERNEL_MINIMUM})
  {
    std::vector<vertex_descriptor> fp;
    bof_test::expect_numerical_error(
        [&] { CGAL_bof::detect_feature_points(tm, with_eigenvector_entry(basis, 40, 5, nan), std::back_inserter(fp),
                                              bp::extremum_rule(rule)); },
        {"mesh: feature points: ", "NaN"});
  }
  // lambda_2 sets the large time t_L.
  Eigen::VectorXd values = basis.eigenvalues();
  values[1] = nan;
  std::vector<vertex_descriptor> fp;
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::detect_feature_points(tm, CGAL_bof::Laplace_beltrami_eigenbasis(values, basis.eigenvectors(), basis.mass()),
                                            std::back_inserter(fp)); },
      {"feature points", "NaN"});
}

TEST(MappingFunction, NanEigenvectorEntryIsAnErrorNamingTheDistanceToAFeaturePoint)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(30));
  std::vector<vertex_descriptor> fp;
  CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
  ASSERT_GE(fp.size(), 2u);
  std::vector<double> f(num_vertices(tm));
  auto map = boost::make_iterator_property_map(f.begin(), get(CGAL::vertex_index, tm));
  // With several feature points the minimum would hide the NaN of the row.
  for(auto aggregation : {CGAL_bof::Mapping_aggregation::MINIMUM, CGAL_bof::Mapping_aggregation::MAXIMUM})
  {
    const std::string m = bof_test::expect_numerical_error(
        [&] { CGAL_bof::compute_mapping_function(tm, with_eigenvector_entry(basis, 40, 5, std::numeric_limits<double>::quiet_NaN()),
                                                 fp, map, bp::mapping_aggregation(aggregation)); },
        {"mesh: mapping function: ", "NaN"});
#ifdef NDEBUG
    EXPECT_NE(m.find("spectral distance to feature point (vertex row " + std::to_string(fp[0].idx()) + ") is NaN at index 40"),
              std::string::npos) << m;
#endif
  }
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::compute_mapping_function(tm, with_eigenvector_entry(basis, 40, 5, std::numeric_limits<double>::infinity()),
                                               fp, map); },
      {"mapping function", "inf"});
}

TEST(ShapeCurves, BoundaryOnlyStripYieldsNoCurveAndSaysWhy)
{
  bof_test::Soup s;
  for(int i = 0; i <= 40; ++i)
  {
    s.points.push_back({double(i) / 4, 0, 0});
    s.points.push_back({double(i) / 4, 1, 0});
  }
  for(std::size_t i = 0; i < 40; ++i)
  {
    s.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 3});
    s.triangles.push_back({2 * i, 2 * i + 3, 2 * i + 1});
  }
  const Mesh tm = bof_test::to_mesh<Mesh>(s);
  CGAL_bof::Level_curve_statistics st;
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::extract_shape_curves(tm, std::back_inserter(curves), bp::number_of_eigenpairs(20).curve_statistics(&st));
  EXPECT_TRUE(curves.empty());
  EXPECT_GT(st.open_loops_dropped, 0u);
  EXPECT_EQ(st.empty_levels, 25u);
}

TEST(ShapeCurves, RealSubsetModelsGiveClosedCurvesOnTwentyFiveLevels)
{
  const std::string dir = bof_test::data_dir() + "/shrec10_subset25/meshes";
  if(!bof_test::file_exists(dir + "/T8.off")) GTEST_SKIP() << "data not found: " << dir;
  const char* models[] = {"T8", "T24", "T37", "T39", "T42", "T0", "T2", "T16", "T20", "T25", "T7", "T17", "T18",
                          "T21", "T28", "T27", "T50", "T52", "T59", "T75", "T10", "T13", "T29", "T33", "T34"};
  std::size_t total = 0;
  for(const char* m : models)
  {
    Mesh tm;
    std::vector<CGAL_bof::Closed_curve_3> curves;
    std::vector<vertex_descriptor> fp;
    CGAL_bof::Level_curve_statistics st;
    CGAL_bof::extract_shape_curves_from_file(dir + "/" + m + ".off", tm, std::back_inserter(curves),
                                             bp::feature_points_output(std::back_inserter(fp)).curve_statistics(&st));
    EXPECT_GE(fp.size(), 2u) << m;
    EXPECT_EQ(st.levels, 25u) << m;
    EXPECT_LE(st.empty_levels, 3u) << m;
    EXPECT_GE(curves.size(), 25u) << m;
    for(const auto& c : curves)
    {
      ASSERT_EQ(c.size(), 100u);
      ASSERT_TRUE(c.samples().allFinite());
      double max_step = 0;
      for(std::size_t i = 0; i < c.size(); ++i) max_step = std::max(max_step, (c.sample((i + 1) % c.size()) - c.sample(i)).norm());
      EXPECT_LT(max_step, 0.05) << m << " level " << c.level; // closed: no long closing segment
    }
    total += curves.size();
  }
  std::cout << "curves over the 25 models: " << total << std::endl;
}
