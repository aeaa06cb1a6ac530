// Partial and combined queries (the seed paper's §7): the generators and the pipeline on their
// meshes. The procedural tests always run; the tests on SHREC'10 models skip when the data is absent.
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Datasets/make_combined_model.h>
#include <CGAL_bof/Datasets/make_partial_model.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Preparation/fill_holes.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

#include "test_meshes.h"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
using CGAL_bof::Partial_mode;

namespace {

const Partial_mode all_modes[] = {Partial_mode::BALL, Partial_mode::PLANE, Partial_mode::GROW};
const double fractions[] = {0.1, 0.2, 0.3};

std::string shrec_file(const std::string& id) { return bof_test::data_dir() + "/shrec10_nonrigid/meshes/" + id + ".off"; }
bool have_shrec() { return bof_test::file_exists(shrec_file("T0")); }

// One model of each of the ten SHREC'10 classes (classes.csv).
const char* const shrec_models[] = {"T0" /*humans*/,  "T1" /*hands*/,   "T3" /*crabs*/,  "T4" /*octopuses*/,
                                    "T5" /*spectacles*/, "T6" /*spiders*/, "T7" /*pliers*/, "T8" /*ants*/,
                                    "T10" /*teddy*/,  "T27" /*snakes*/};

template <class TM>
TM read_model(const std::string& id)
{
  TM tm;
  CGAL_bof::read_triangle_mesh(shrec_file(id), tm);
  return tm;
}

// A mesh as points and faces, in the order of vertices() and faces(); each face rotated so that
// its smallest index comes first (the cyclic order, i.e. the orientation, is kept).
struct Indexed
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> faces;
  bool operator==(const Indexed& o) const { return points == o.points && faces == o.faces; }
};

std::array<std::size_t, 3> canonical(std::array<std::size_t, 3> t)
{
  while(t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

template <class TM>
Indexed indexed(const TM& tm)
{
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  Indexed r;
  std::map<vertex_descriptor, std::size_t> id;
  for(vertex_descriptor v : vertices(tm))
  {
    id[v] = r.points.size();
    const auto& p = get(CGAL::vertex_point, tm, v);
    r.points.push_back({p.x(), p.y(), p.z()});
  }
  for(auto f : faces(tm))
  {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
    {
      if(k < 3) t[k] = id[source(h, tm)];
      ++k;
    }
    EXPECT_EQ(k, 3u);
    r.faces.push_back(canonical(t));
  }
  return r;
}

std::size_t number_of_components(const Mesh& tm)
{
  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  return PMP::connected_components(tm, fcc);
}

std::size_t number_of_non_manifold_vertices(const Mesh& tm)
{
  std::size_t n = 0;
  for(auto v : vertices(tm))
    if(PMP::is_non_manifold_vertex(v, tm)) ++n;
  return n;
}

long euler_characteristic(const Mesh& tm)
{
  return long(num_vertices(tm)) - long(num_edges(tm)) + long(num_faces(tm));
}

// One input model with its partial versions (every mode and fraction), computed once.
struct Partial_case
{
  std::string name;
  Partial_mode mode;
  CGAL_bof::Ball_distance distance;
  double fraction;
  CGAL_bof::Partial_model_report report;
  Mesh partial;
  std::vector<std::size_t> origin;
};

struct Model
{
  std::string name;
  Mesh mesh;
  std::vector<Partial_case> cases;
};

void make_cases(Model& m, bool with_diffusion)
{
  const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(m.mesh);
  for(Partial_mode mode : all_modes)
    for(int diffusion = 0; diffusion < (mode == Partial_mode::BALL && with_diffusion ? 2 : 1); ++diffusion)
      for(double f : fractions)
      {
        Partial_case c;
        c.name = m.name + " " + CGAL_bof::partial_mode_name(mode) + (diffusion ? " (diffusion)" : "") + " " +
                 std::to_string(f);
        c.mode = mode;
        c.distance = diffusion ? CGAL_bof::Ball_distance::DIFFUSION : CGAL_bof::Ball_distance::GEODESIC;
        c.fraction = f;
        c.report = CGAL_bof::make_partial_model(m.mesh, mode, f, c.partial,
                                                bp::random_seed(1u).eigenbasis(&basis).ball_distance(c.distance)
                                                    .vertex_origin_output(&c.origin));
        m.cases.push_back(std::move(c));
      }
}

// The models of the partial tests: the jack always, the ten SHREC'10 models when available.
const std::vector<std::unique_ptr<Model>>& partial_models()
{
  static std::vector<std::unique_ptr<Model>> models;
  if(models.empty())
  {
    models.emplace_back(new Model{"jack", bof_test::to_mesh<Mesh>(bof_test::jack()), {}});
    make_cases(*models.back(), true);
    if(have_shrec())
      for(const char* id : shrec_models)
      {
        models.emplace_back(new Model{id, read_model<Mesh>(id), {}});
        make_cases(*models.back(), id == std::string("T0"));
      }
  }
  return models;
}

// Undirected edges of the boundary of `tm`, as pairs of vertex rows.
std::set<std::pair<std::size_t, std::size_t>> boundary_edges(const Mesh& tm)
{
  std::set<std::pair<std::size_t, std::size_t>> e;
  for(auto h : halfedges(tm))
    if(is_border(h, tm))
    {
      const std::size_t a = source(h, tm).idx(), b = target(h, tm).idx();
      e.insert({std::min(a, b), std::max(a, b)});
    }
  return e;
}

// Checks the curves of a mesh with boundary: finite, closed, every sample inside a face of the
// mesh and never on a boundary edge or at a boundary vertex.
void expect_curves_inside(const Mesh& tm, const std::vector<CGAL_bof::Closed_curve_3>& curves, const std::string& what)
{
  const auto border = boundary_edges(tm);
  std::set<std::size_t> border_vertices;
  for(const auto& e : border)
  {
    border_vertices.insert(e.first);
    border_vertices.insert(e.second);
  }
  std::set<std::array<std::size_t, 3>> face_set;
  for(const auto& t : indexed(tm).faces)
  {
    std::array<std::size_t, 3> s = t;
    std::sort(s.begin(), s.end());
    face_set.insert(s);
  }
  for(const auto& c : curves)
  {
    ASSERT_EQ(c.size(), 100u) << what;
    ASSERT_TRUE(c.samples().allFinite()) << what << " level " << c.level;
    ASSERT_TRUE(std::isfinite(c.level_value) && std::isfinite(c.length) && c.length > 0) << what;
    ASSERT_EQ(c.locations.size(), c.size()) << what;
    double max_step = 0;
    for(std::size_t i = 0; i < c.size(); ++i)
      max_step = std::max(max_step, (c.sample((i + 1) % c.size()) - c.sample(i)).norm());
    EXPECT_LT(max_step, 0.05) << what << " level " << c.level << ": not closed";
    for(const auto& loc : c.locations)
    {
      std::array<std::size_t, 3> s = loc.vertices;
      std::sort(s.begin(), s.end());
      ASSERT_TRUE(face_set.count(s)) << what << ": a sample is not in a face of the mesh";
      std::size_t zero = 0;
      for(int k = 0; k < 3; ++k)
      {
        ASSERT_TRUE(std::isfinite(loc.weights[k])) << what;
        if(std::abs(loc.weights[k]) <= 1e-12) ++zero;
      }
      for(int k = 0; k < 3; ++k)
      {
        if(zero == 1 && std::abs(loc.weights[k]) <= 1e-12)
        {
          const std::size_t a = loc.vertices[(k + 1) % 3], b = loc.vertices[(k + 2) % 3];
          EXPECT_FALSE(border.count({std::min(a, b), std::max(a, b)})) << what << ": a sample on a boundary edge";
        }
        if(zero == 2 && std::abs(loc.weights[k]) > 1e-12)
        {
          EXPECT_FALSE(border_vertices.count(loc.vertices[k])) << what << ": a sample at a boundary vertex";
        }
      }
    }
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Partial models

TEST(PartialModel, RemovesTheRequestedFractionOfTheAreaInEveryModeWithinTwoPercent)
{
  std::size_t checked = 0, pieces = 0, pinched = 0, ears = 0;
  double worst = 0;
  for(const auto& m : partial_models())
  {
    const double input_area = PMP::area(m->mesh);
    for(const auto& c : m->cases)
    {
      const double removed = 1 - PMP::area(c.partial) / input_area;
      EXPECT_NEAR(removed, c.fraction, 0.02) << c.name;
      EXPECT_NEAR(c.report.removed_fraction, removed, 1e-9) << c.name << ": the report must measure the output";
      EXPECT_EQ(c.report.requested_fraction, c.fraction);
      EXPECT_EQ(c.report.vertices, num_vertices(c.partial)) << c.name;
      EXPECT_EQ(c.report.faces, num_faces(c.partial)) << c.name;
      worst = std::max(worst, std::abs(removed - c.fraction));
      pieces += c.report.components_dropped;
      pinched += c.report.pinched_vertices_fixed;
      ears += c.report.ears_removed;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12u);
  EXPECT_GT(ears, 0u) << "the cleaning was never exercised";
  std::cout << checked << " partial models, largest deviation of the removed fraction " << worst << "; cleaning dropped "
            << pieces << " pieces, fixed " << pinched << " pinched vertices, removed " << ears << " ears" << std::endl;
}

TEST(PartialModel, IsOneConnectedTwoManifoldTriangleMeshWithBoundary)
{
  for(const auto& m : partial_models())
    for(const auto& c : m->cases)
    {
      const Mesh& p = c.partial;
      ASSERT_FALSE(faces(p).empty()) << c.name;
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(p)) << c.name;
      EXPECT_TRUE(CGAL::is_triangle_mesh(p)) << c.name;
      EXPECT_EQ(number_of_non_manifold_vertices(p), 0u) << c.name;
      EXPECT_EQ(number_of_components(p), 1u) << c.name;
      EXPECT_FALSE(CGAL::is_closed(p)) << c.name;
      std::vector<Mesh::Halfedge_index> cycles;
      PMP::extract_boundary_cycles(p, std::back_inserter(cycles));
      EXPECT_GE(cycles.size(), 1u) << c.name;
      EXPECT_EQ(cycles.size(), c.report.boundary_loops) << c.name;
      EXPECT_EQ(euler_characteristic(p), c.report.euler_characteristic) << c.name;
      // Removing whole faces: every vertex and face is one of the input, with its orientation.
      ASSERT_EQ(c.origin.size(), num_vertices(p)) << c.name;
      const Indexed in = indexed(m->mesh), out = indexed(p);
      const std::set<std::array<std::size_t, 3>> input_faces(in.faces.begin(), in.faces.end());
      for(std::size_t v = 0; v < out.points.size(); ++v) ASSERT_EQ(out.points[v], in.points[c.origin[v]]) << c.name;
      for(const auto& t : out.faces)
        ASSERT_TRUE(input_faces.count(canonical({c.origin[t[0]], c.origin[t[1]], c.origin[t[2]]})))
            << c.name << ": a face that is not a face of the input (or with another orientation)";
    }
}

TEST(PartialModel, TheBallIsCentredOnAFeaturePointAndTheCleaningLeavesNoEar)
{
  const auto& jack_model = *partial_models().front();
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(jack_model.mesh);
  std::vector<Mesh::Vertex_index> fp;
  CGAL_bof::detect_feature_points(jack_model.mesh, basis, std::back_inserter(fp));
  for(const auto& c : jack_model.cases)
  {
    if(c.mode == Partial_mode::BALL)
    {
      bool is_feature = false;
      for(auto v : fp) is_feature = is_feature || v.idx() == c.report.center_vertex;
      EXPECT_TRUE(is_feature) << c.name;
      // The centre was removed with the ball.
      for(std::size_t o : c.origin) EXPECT_NE(o, c.report.center_vertex) << c.name;
    }
    // No kept face has two boundary edges (ears are removed).
    for(auto f : faces(c.partial))
    {
      int border = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, c.partial), c.partial))
        if(is_border(opposite(h, c.partial), c.partial)) ++border;
      EXPECT_LT(border, 2) << c.name;
    }
  }
}

TEST(PartialModel, SameSeedGivesTheSameMeshAnotherSeedAnotherOne)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  const auto basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  for(Partial_mode mode : all_modes)
  {
    std::vector<Indexed> results;
    std::set<std::size_t> centres;
    for(unsigned seed = 0; seed < 6; ++seed)
    {
      Mesh a, b;
      const auto ra = CGAL_bof::make_partial_model(tm, mode, 0.2, a, bp::random_seed(seed).eigenbasis(&basis));
      CGAL_bof::make_partial_model(tm, mode, 0.2, b, bp::random_seed(seed).eigenbasis(&basis));
      EXPECT_TRUE(indexed(a) == indexed(b)) << CGAL_bof::partial_mode_name(mode) << " seed " << seed;
      results.push_back(indexed(a));
      centres.insert(ra.center_vertex);
    }
    if(mode == Partial_mode::BALL)
    {
      // The seed chooses among the extremities: several of them over six seeds.
      EXPECT_GE(centres.size(), 2u);
      std::size_t distinct = 0;
      for(std::size_t i = 0; i < results.size(); ++i)
      {
        bool seen = false;
        for(std::size_t j = 0; j < i; ++j) seen = seen || results[i] == results[j];
        if(!seen) ++distinct;
      }
      EXPECT_EQ(distinct, centres.size()) << "one partial model per centre";
    }
    else
      for(std::size_t i = 1; i < results.size(); ++i)
        EXPECT_FALSE(results[i] == results[i - 1]) << CGAL_bof::partial_mode_name(mode) << " seeds " << i - 1 << ", " << i;
  }
}

TEST(PartialModel, SurfaceMeshAndPolyhedronGiveTheSameMesh)
{
  // The default path (the eigenbasis and the feature points computed inside) on both types.
  const bof_test::Soup s = bof_test::jack();
  const Mesh sm = bof_test::to_mesh<Mesh>(s);
  const Polyhedron ph = bof_test::to_mesh<Polyhedron>(s);
  for(Partial_mode mode : all_modes)
  {
    Mesh a;
    Polyhedron b;
    const auto ra = CGAL_bof::make_partial_model(sm, mode, 0.2, a, bp::random_seed(3u));
    const auto rb = CGAL_bof::make_partial_model(ph, mode, 0.2, b, bp::random_seed(3u));
    EXPECT_TRUE(indexed(a) == indexed(b)) << CGAL_bof::partial_mode_name(mode);
    EXPECT_EQ(ra.removed_fraction, rb.removed_fraction);
    EXPECT_EQ(ra.summary(), rb.summary());
  }
  if(have_shrec())
  {
    const Mesh rs = read_model<Mesh>("T8");
    const Polyhedron rp = read_model<Polyhedron>("T8");
    Mesh a;
    Polyhedron b;
    CGAL_bof::make_partial_model(rs, Partial_mode::BALL, 0.3, a, bp::random_seed(9u));
    CGAL_bof::make_partial_model(rp, Partial_mode::BALL, 0.3, b, bp::random_seed(9u));
    EXPECT_TRUE(indexed(a) == indexed(b)) << "T8";
  }
}

TEST(PartialModel, TooLargeFractionOrTooSmallRemainderIsAClearError)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  Mesh out;
  auto message = [&](Partial_mode mode, double f, const auto& np) -> std::string {
    try
    {
      CGAL_bof::make_partial_model(tm, mode, f, out, np);
    }
    catch(const CGAL_bof::Invalid_input& e)
    {
      return e.what();
    }
    return "no error";
  };
  const auto seed = bp::random_seed(1u);
  for(double f : {0.95, 1.0, 0.0, -0.1, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_NE(message(Partial_mode::PLANE, f, seed).find("must be in (0, 0.9]"), std::string::npos) << f;
  std::string m = message(Partial_mode::GROW, 0.3, seed.minimum_remaining_vertices(std::size_t(2000)));
  EXPECT_NE(m.find("the remaining part is too small"), std::string::npos) << m;
  EXPECT_NE(m.find("vertices"), std::string::npos) << m;
  m = message(Partial_mode::PLANE, 0.3, seed.minimum_remaining_area(0.8));
  EXPECT_NE(m.find("the remaining part is too small"), std::string::npos) << m;
  EXPECT_NE(m.find("of the area"), std::string::npos) << m;
  // An icosahedron has 12 vertices: whatever is removed, fewer than 100 remain.
  const Mesh small = bof_test::to_mesh<Mesh>(bof_test::icosphere(0));
  try
  {
    CGAL_bof::make_partial_model(small, Partial_mode::PLANE, 0.2, out, bp::random_seed(1u).area_tolerance(0.2));
    ADD_FAILURE() << "no error on a 12-vertex model";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("too small"), std::string::npos) << e.what();
  }
  // A target that removal cannot reach: the message gives the closest fraction.
  m = message(Partial_mode::PLANE, 0.5, seed.area_tolerance(1e-9).number_of_attempts(std::size_t(2)));
  EXPECT_NE(m.find("could not remove 0.5"), std::string::npos) << m;
  EXPECT_NE(m.find("the closest was"), std::string::npos) << m;
  // Bad input meshes.
  bof_test::Soup two = bof_test::icosphere(3), other = bof_test::transformed(bof_test::icosphere(3), 0, {0, 0, 1}, 1, {5, 0, 0});
  for(auto t : other.triangles) two.triangles.push_back({t[0] + two.points.size(), t[1] + two.points.size(), t[2] + two.points.size()});
  two.points.insert(two.points.end(), other.points.begin(), other.points.end());
  const Mesh disconnected = bof_test::to_mesh<Mesh>(two);
  EXPECT_THROW(CGAL_bof::make_partial_model(disconnected, Partial_mode::PLANE, 0.2, out), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::make_partial_model(Mesh(), Partial_mode::PLANE, 0.2, out), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::partial_mode_from_name("cube"), CGAL_bof::Invalid_input);
  EXPECT_EQ(CGAL_bof::partial_mode_from_name("grow"), Partial_mode::GROW);
}

TEST(PartialModel, GivenBallCentreIsTheCentreOfARoundCap)
{
  // On a sphere the geodesic ball is a spherical cap: the removed vertices are the nearest to the
  // centre, up to the jagged rim (about one edge, 0.08 here).
  const Mesh tm = bof_test::to_mesh<Mesh>(bof_test::icosphere(4));
  const Mesh::Vertex_index centre(7);
  Mesh out;
  std::vector<std::size_t> origin;
  const auto r = CGAL_bof::make_partial_model(tm, Partial_mode::BALL, 0.15, out,
                                              bp::ball_center(centre).vertex_origin_output(&origin));
  EXPECT_EQ(r.center_vertex, 7u);
  EXPECT_EQ(r.attempts, 1u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_NEAR(r.removed_fraction, 0.15, 0.02);
  const std::set<std::size_t> kept(origin.begin(), origin.end());
  EXPECT_FALSE(kept.count(7)) << "the centre is removed";
  const auto& p0 = tm.point(centre);
  double nearest_kept = 1e30, farthest_removed = 0;
  for(auto v : vertices(tm))
  {
    const double d = std::sqrt(CGAL::squared_distance(tm.point(v), p0));
    if(kept.count(v.idx())) nearest_kept = std::min(nearest_kept, d);
    else farthest_removed = std::max(farthest_removed, d);
  }
  EXPECT_GT(nearest_kept, farthest_removed - 0.1);
  // The cap of 15% of the sphere's area has a chord radius sqrt(2 h), h = 0.3.
  EXPECT_NEAR(nearest_kept, std::sqrt(0.6), 0.1);
}

TEST(PartialModel, WithCutsIgnoredThePipelineDropsTheOpenLoopsAndKeepsClosedCurvesAwayFromTheBoundary)
{
  std::size_t runs = 0, open_dropped = 0;
  for(const auto& m : partial_models())
  {
    if(m->name != "jack" && m->name != "T0" && m->name != "T8" && m->name != "T7") continue;
    for(const auto& c : m->cases)
    {
      if(c.fraction != 0.2 || c.distance != CGAL_bof::Ball_distance::GEODESIC) continue;
      std::vector<CGAL_bof::Closed_curve_3> curves;
      CGAL_bof::Level_curve_statistics st;
      CGAL_bof::extract_shape_curves(
          c.partial, std::back_inserter(curves),
          bp::keep_surface_locations(true).curve_statistics(&st).boundary_extremity_min_edges(std::size_t(0)));
      EXPECT_GE(curves.size(), 10u) << c.name;
      EXPECT_EQ(st.curves, curves.size()) << c.name;
      expect_curves_inside(c.partial, curves, c.name);
      open_dropped += st.open_loops_dropped;
      ++runs;
    }
  }
  EXPECT_GE(runs, 3u);
  EXPECT_GT(open_dropped, 0u) << "the boundary cut no level set: the test does not test the boundary";
}

TEST(PartialModel, ACutIsAnExtremityTheMappingIsZeroOnItAndNoLevelSetReachesIt)
{
  // With the default (a boundary loop of >= 6 edges is a cut, hence an extremity), F = 0 along the
  // cut, no loop is dropped for reaching the boundary, and the partial model keeps more of the
  // complete model's curves than when cuts are ignored (then its levels that cross the cut lose
  // their curves).
  std::size_t runs = 0, closer = 0;
  for(const auto& m : partial_models())
  {
    if(m->name != "jack" && m->name != "T0" && m->name != "T8" && m->name != "T7") continue;
    std::vector<CGAL_bof::Closed_curve_3> complete;
    CGAL_bof::extract_shape_curves(m->mesh, std::back_inserter(complete));
    for(const auto& c : m->cases)
    {
      if(c.fraction != 0.2 || c.distance != CGAL_bof::Ball_distance::GEODESIC) continue;
      auto fmap = get(CGAL::dynamic_vertex_property_t<double>(), c.partial);
      std::vector<CGAL_bof::Closed_curve_3> with_cut, without_cut;
      CGAL_bof::Level_curve_statistics st;
      CGAL_bof::extract_shape_curves(c.partial, std::back_inserter(with_cut),
                                     bp::keep_surface_locations(true).curve_statistics(&st).vertex_mapping_map(fmap));
      CGAL_bof::extract_shape_curves(c.partial, std::back_inserter(without_cut),
                                     bp::boundary_extremity_min_edges(std::size_t(0)));
      std::size_t border_vertices = 0;
      for(auto v : vertices(c.partial))
        if(CGAL::is_border(v, c.partial))
        {
          EXPECT_EQ(get(fmap, v), 0.0) << c.name;
          ++border_vertices;
        }
      EXPECT_GE(border_vertices, 6u) << c.name;
      EXPECT_EQ(st.open_loops_dropped, 0u) << c.name;
      expect_curves_inside(c.partial, with_cut, c.name);
      const auto gap = [&](std::size_t n) { return std::abs(double(n) - double(complete.size())); };
      if(gap(with_cut.size()) < gap(without_cut.size())) ++closer;
      ++runs;
    }
  }
  EXPECT_GE(runs, 3u);
  EXPECT_GE(closer, runs - 1) << "treating the cut as an extremity should keep the curve count closer to the complete model's";
}

// The eigenbases of the ten SHREC'10 models, of their 20 % ball partial versions, and of these
// with the cut closed by fill_holes(), computed once.
struct Hks_test_bases
{
  std::vector<CGAL_bof::Laplace_beltrami_eigenbasis> originals, partials, filled;
};
const Hks_test_bases& hks_test_bases()
{
  static const Hks_test_bases b = [] {
    Hks_test_bases r;
    for(const auto& m : partial_models())
      for(const Partial_case& c : m->cases)
        if(c.mode == Partial_mode::BALL && c.distance == CGAL_bof::Ball_distance::GEODESIC && c.fraction == 0.2 && m->name != "jack")
        {
          r.originals.push_back(CGAL_bof::compute_laplace_beltrami_eigenbasis(m->mesh));
          r.partials.push_back(CGAL_bof::compute_laplace_beltrami_eigenbasis(c.partial));
          Mesh closed = c.partial;
          CGAL_bof::fill_holes(closed);
          EXPECT_TRUE(CGAL::is_closed(closed)) << c.name;
          CGAL_bof::prepare_triangle_mesh(closed);
          r.filled.push_back(CGAL_bof::compute_laplace_beltrami_eigenbasis(closed));
        }
    return r;
  }();
  return b;
}

// The eigenbases are those of unit-area meshes: a model that lost a fifth of its area is enlarged by
// 1/√0.8, and away from the cut its heat kernel signatures at time t are the original's at 0.8 t.
// Searching the time scale of the partial model (s ≥ 1) brings its HKS histogram back towards its
// original's; searching that of the original (the wrong direction) does not.
TEST(PartialModel, HksTimeScaleSearchOnThePartialSideBringsItBackToItsOriginal)
{
  if(!have_shrec()) GTEST_SKIP() << "SHREC'10 data not found under " << bof_test::data_dir();
  const std::vector<CGAL_bof::Laplace_beltrami_eigenbasis>& originals = hks_test_bases().originals;
  const std::vector<CGAL_bof::Laplace_beltrami_eigenbasis>& partials = hks_test_bases().partials;
  ASSERT_EQ(originals.size(), 10u);
  const CGAL_bof::Hks_vocabulary voc = CGAL_bof::build_hks_vocabulary(originals, bp::number_of_words(32));
  const std::vector<double> scales = CGAL_bof::hks_time_scales(1.5);
  double plain = 0, partial_side = 0, original_side = 0;
  int partial_side_better = 0;
  for(std::size_t i = 0; i < originals.size(); ++i)
  {
    const Eigen::VectorXd o = voc.histogram(originals[i]), p = voc.histogram(partials[i]);
    const double d = (p - o).lpNorm<1>();
    double dp = d, dq = d;
    for(double s : scales)
    {
      dp = std::min(dp, (voc.histogram(partials[i], s) - o).lpNorm<1>());
      dq = std::min(dq, (voc.histogram(originals[i], s) - p).lpNorm<1>());
    }
    plain += d;
    partial_side += dp;
    original_side += dq;
    partial_side_better += dp < 0.9 * d;
  }
  // Measured (2026-12-15): plain 6.19, partial side 4.78, original side 5.82, 7 of 10 better by 10 %.
  EXPECT_LT(partial_side, 0.85 * plain) << "plain " << plain << ", partial side " << partial_side;
  EXPECT_LT(partial_side, 0.9 * original_side) << "partial side " << partial_side << ", original side " << original_side;
  EXPECT_GT(original_side, 0.9 * plain) << "plain " << plain << ", original side " << original_side;
  EXPECT_GE(partial_side_better, 6);
}

TEST(PartialModel, FillingTheCutBringsTheHksBagBackToItsOriginal)
{
  // Near a cut the Laplacian has Neumann conditions: the signatures of the vertices there are not
  // those of the complete model. A faired patch over the cut removes most of that difference.
  if(!have_shrec()) GTEST_SKIP() << "SHREC'10 data not found under " << bof_test::data_dir();
  const Hks_test_bases& b = hks_test_bases();
  ASSERT_EQ(b.filled.size(), 10u);
  const CGAL_bof::Hks_vocabulary voc = CGAL_bof::build_hks_vocabulary(b.originals, bp::number_of_words(32));
  std::vector<Eigen::VectorXd> o, p, f;
  for(std::size_t i = 0; i < b.originals.size(); ++i)
  {
    o.push_back(voc.histogram(b.originals[i]));
    p.push_back(voc.histogram(b.partials[i]));
    f.push_back(voc.histogram(b.filled[i]));
  }
  double cut = 0, filled = 0;
  int filled_better = 0, cut_nearest_own = 0, filled_nearest_own = 0;
  for(std::size_t i = 0; i < o.size(); ++i)
  {
    const double dp = (p[i] - o[i]).lpNorm<1>(), df = (f[i] - o[i]).lpNorm<1>();
    cut += dp;
    filled += df;
    filled_better += df < 0.8 * dp;
    auto nearest_is_own = [&](const Eigen::VectorXd& q) {
      std::size_t best = 0;
      for(std::size_t j = 1; j < o.size(); ++j)
        if((q - o[j]).lpNorm<1>() < (q - o[best]).lpNorm<1>()) best = j;
      return best == i;
    };
    cut_nearest_own += nearest_is_own(p[i]);
    filled_nearest_own += nearest_is_own(f[i]);
  }
  std::cout << "HKS distance to the original, summed over 10 models: cut " << cut << ", filled " << filled << "; "
            << filled_better << " of 10 better by 20 %; nearest original is its own: cut " << cut_nearest_own
            << ", filled " << filled_nearest_own << std::endl;
  // Measured (2026-12-15): cut 6.19, filled 3.68; 8 of 10 better by 20 %; own original nearest 6 -> 9.
  EXPECT_LT(filled, 0.7 * cut);
  EXPECT_GE(filled_better, 7);
  EXPECT_GE(filled_nearest_own, 8);
  EXPECT_GT(filled_nearest_own, cut_nearest_own);
}

TEST(PartialModel, AHoleOfOneMissingTriangleIsNotACut)
{
  // A closed mesh with one face removed has a 3-edge boundary loop: a hole, below the default
  // threshold of 6 edges, so the mapping function is exactly the one with boundaries ignored.
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::jack());
  CGAL::Euler::remove_face(halfedge(*faces(tm).begin(), tm), tm);
  tm.collect_garbage();
  ASSERT_FALSE(CGAL::is_closed(tm));
  const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  std::vector<Mesh::Vertex_index> fp;
  CGAL_bof::detect_feature_points(tm, basis, std::back_inserter(fp));
  auto f_default = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto f_ignored = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto f_cut = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  CGAL_bof::compute_mapping_function(tm, basis, fp, f_default);
  CGAL_bof::compute_mapping_function(tm, basis, fp, f_ignored, bp::boundary_extremity_min_edges(std::size_t(0)));
  CGAL_bof::compute_mapping_function(tm, basis, fp, f_cut, bp::boundary_extremity_min_edges(std::size_t(3)));
  std::size_t differ = 0;
  for(auto v : vertices(tm))
  {
    EXPECT_EQ(get(f_default, v), get(f_ignored, v));
    if(CGAL::is_border(v, tm)) EXPECT_EQ(get(f_cut, v), 0.0); // with a threshold of 3 it is a cut
    if(get(f_cut, v) != get(f_ignored, v)) ++differ;
  }
  EXPECT_GT(differ, 0u);
}

// ---------------------------------------------------------------------------------------------
// Combined models

namespace {

void expect_valid_combined(const Mesh& c, const CGAL_bof::Combined_model_report& r, double area_a, double area_b,
                           long euler_a, long euler_b, const std::string& what)
{
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(c)) << what;
  EXPECT_TRUE(CGAL::is_triangle_mesh(c)) << what;
  EXPECT_TRUE(CGAL::is_closed(c)) << what;
  EXPECT_EQ(number_of_non_manifold_vertices(c), 0u) << what;
  EXPECT_EQ(number_of_components(c), 1u) << what;
  EXPECT_EQ(euler_characteristic(c), euler_a + euler_b - 2) << what;
  EXPECT_EQ(r.euler_characteristic, euler_characteristic(c)) << what;
  EXPECT_EQ(r.vertices(), num_vertices(c)) << what;
  EXPECT_EQ(r.faces(), num_faces(c)) << what;
  EXPECT_TRUE(PMP::is_outward_oriented(c)) << what;
  const double area = PMP::area(c);
  EXPECT_NEAR(area, r.combined_area, 1e-9 * area) << what;
  EXPECT_NEAR(area / (area_a + area_b), 1.0, 0.05) << what;
  EXPECT_GT(r.bridge_area, 0.0) << what;
  EXPECT_GT(r.bridge_faces, 0u) << what;
}

} // namespace

TEST(CombinedModel, TwoSpheresGiveOneClosedSphereWhoseBridgeTouchesNothing)
{
  const Mesh a = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  const Mesh b = bof_test::to_mesh<Mesh>(bof_test::perturbed(bof_test::icosphere(3, 0.7), 0.02, 4));
  const double area_a = PMP::area(a), area_b = PMP::area(b);
  for(const std::array<double, 3>& axis : {std::array<double, 3>{1, 0, 0}, std::array<double, 3>{0.3, -1, 0.5}})
    for(double neck : {1.0, 0.5})
    {
      Mesh c;
      const auto r = CGAL_bof::make_combined_model(a, b, c, bp::combination_axis(axis).bridge_neck(neck));
      const std::string what = "axis " + std::to_string(axis[1]) + " neck " + std::to_string(neck);
      expect_valid_combined(c, r, area_a, area_b, 2, 2, what);
      EXPECT_FALSE(PMP::does_self_intersect(c)) << what;
      EXPECT_TRUE(r.angular_parametrization) << what;
      EXPECT_NEAR(r.hole_area_a / area_a, 0.01, 0.01) << what;
      EXPECT_NEAR(r.hole_area_b / area_b, 0.01, 0.01) << what;
      // The parts: a unchanged, b translated, then the bridge.
      const Indexed ia = indexed(a), ib = indexed(b), ic = indexed(c);
      std::size_t row = 0;
      for(std::size_t v = 0; v < ia.points.size() && row < r.vertices_from_a; ++v)
        if(ic.points[row] == ia.points[v]) ++row;
      EXPECT_EQ(row, r.vertices_from_a) << what << ": the vertices of a, in order, come first";
      std::size_t matched = 0;
      for(std::size_t v = 0; v < ib.points.size() && matched < r.vertices_from_b; ++v)
      {
        const auto& q = ic.points[r.vertices_from_a + matched];
        bool same = true;
        for(int k = 0; k < 3; ++k) same = same && std::abs(q[k] - (ib.points[v][k] + r.translation[k])) < 1e-12;
        if(same) ++matched;
      }
      EXPECT_EQ(matched, r.vertices_from_b) << what << ": then those of b, translated";
      // The gap between the extreme points along the axis.
      const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      double max_a = -1e30, min_b = 1e30;
      for(std::size_t v = 0; v < r.vertices_from_a; ++v)
        max_a = std::max(max_a, (ic.points[v][0] * axis[0] + ic.points[v][1] * axis[1] + ic.points[v][2] * axis[2]) / n);
      for(std::size_t v = r.vertices_from_a; v < r.vertices_from_a + r.vertices_from_b; ++v)
        min_b = std::min(min_b, (ic.points[v][0] * axis[0] + ic.points[v][1] * axis[1] + ic.points[v][2] * axis[2]) / n);
      EXPECT_GE(min_b - max_a, r.gap - 1e-9) << what << ": the parts are separated by at least the gap";
      EXPECT_NEAR(r.gap, 0.1 * std::sqrt((area_a + area_b) / 2), 1e-12) << what;
    }
  // A narrower neck makes a smaller bridge.
  Mesh c1, c2;
  const auto r1 = CGAL_bof::make_combined_model(a, b, c1);
  const auto r2 = CGAL_bof::make_combined_model(a, b, c2, bp::bridge_neck(0.3).bridge_length(0.4));
  const auto r3 = CGAL_bof::make_combined_model(a, b, c2, bp::bridge_length(0.4));
  EXPECT_LT(r2.bridge_area, r3.bridge_area);
  EXPECT_LT(r1.bridge_area, r3.bridge_area);
}

TEST(CombinedModel, InwardOrientedPartIsReversed)
{
  bof_test::Soup s = bof_test::icosphere(3);
  for(auto& t : s.triangles) std::swap(t[1], t[2]);
  const Mesh a = bof_test::to_mesh<Mesh>(bof_test::jack());
  const Mesh b = bof_test::to_mesh<Mesh>(s);
  Mesh c;
  const auto r = CGAL_bof::make_combined_model(a, b, c, bp::combination_axis(K::Vector_3(0, 2, 0))); // any vector type
  EXPECT_TRUE(r.b_reversed);
  EXPECT_EQ(r.axis, (std::array<double, 3>{0, 1, 0}));
  expect_valid_combined(c, r, PMP::area(a), PMP::area(b), 2, 2, "jack + inward sphere");
}

TEST(CombinedModel, SurfaceMeshAndPolyhedronGiveTheSameMesh)
{
  const Mesh sa = bof_test::to_mesh<Mesh>(bof_test::jack());
  const Mesh sb = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  const Polyhedron pa = bof_test::to_mesh<Polyhedron>(bof_test::jack());
  const Polyhedron pb = bof_test::to_mesh<Polyhedron>(bof_test::icosphere(3));
  Mesh c1;
  Polyhedron c2;
  Mesh c3;
  CGAL_bof::make_combined_model(sa, sb, c1);
  CGAL_bof::make_combined_model(pa, pb, c2);
  CGAL_bof::make_combined_model(sa, pb, c3); // mixed input types
  EXPECT_TRUE(indexed(c1) == indexed(c2));
  EXPECT_TRUE(indexed(c1) == indexed(c3));
}

TEST(CombinedModel, RealModelsOfDifferentClassesGiveOneClosedManifold)
{
  if(!have_shrec()) GTEST_SKIP() << "data not found: " << shrec_file("T0") << " (set BOF_DATA_DIR)";
  const std::pair<const char*, const char*> pairs[] = {{"T0", "T1"}, {"T8", "T7"}, {"T27", "T10"}, {"T4", "T5"}, {"T3", "T6"}};
  const std::array<double, 3> axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {1, 1, 0}, {-1, 0.2, 0.4}};
  std::size_t k = 0;
  for(const auto& p : pairs)
  {
    const Mesh a = read_model<Mesh>(p.first), b = read_model<Mesh>(p.second);
    Mesh c;
    const auto r = CGAL_bof::make_combined_model(a, b, c, bp::combination_axis(axes[k++]));
    const std::string what = std::string(p.first) + " + " + p.second;
    expect_valid_combined(c, r, PMP::area(a), PMP::area(b), 2, 2, what);
    std::cout << what << ": " << r.summary() << std::endl;
  }
}

TEST(CombinedModel, PipelineFindsCurvesOnBothParts)
{
  const bool real = have_shrec();
  const Mesh a = real ? read_model<Mesh>("T0") : bof_test::to_mesh<Mesh>(bof_test::jack());
  const Mesh b = real ? read_model<Mesh>("T1")
                      : bof_test::to_mesh<Mesh>(bof_test::transformed(bof_test::jack(), 0.7, {1, 2, 3}, 1.0, {0, 0, 0}));
  Mesh c;
  const auto r = CGAL_bof::make_combined_model(a, b, c);
  std::vector<CGAL_bof::Closed_curve_3> curves;
  CGAL_bof::Level_curve_statistics st;
  CGAL_bof::extract_shape_curves(c, std::back_inserter(curves), bp::keep_surface_locations(true).curve_statistics(&st));
  std::size_t on_a = 0, on_b = 0, on_bridge = 0;
  for(const auto& curve : curves)
  {
    ASSERT_TRUE(curve.samples().allFinite());
    ASSERT_EQ(curve.locations.size(), curve.size());
    std::size_t na = 0, nb = 0;
    for(const auto& loc : curve.locations)
    {
      const std::size_t v = loc.vertices[0];
      if(v < r.vertices_from_a) ++na;
      else if(v < r.vertices_from_a + r.vertices_from_b) ++nb;
    }
    if(na == curve.size()) ++on_a;
    else if(nb == curve.size()) ++on_b;
    else ++on_bridge;
  }
  std::cout << (real ? "T0 + T1" : "jack + jack") << ": " << curves.size() << " curves, " << on_a << " on a, " << on_b
            << " on b, " << on_bridge << " through the bridge" << std::endl;
  EXPECT_EQ(st.open_loops_dropped, 0u) << "a closed mesh has no open level set";
  EXPECT_GE(on_a, 5u);
  EXPECT_GE(on_b, 5u);
}

TEST(CombinedModel, BadInputIsAClearError)
{
  const Mesh a = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  Mesh c;
  auto message = [&](const Mesh& x, const Mesh& y, const auto& np) -> std::string {
    try
    {
      CGAL_bof::make_combined_model(x, y, c, np);
    }
    catch(const CGAL_bof::Invalid_input& e)
    {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(a, a, bp::combination_axis(std::array<double, 3>{0, 0, 0})).find("combination_axis"), std::string::npos);
  EXPECT_NE(message(a, a, bp::bridge_length(0.0)).find("bridge_length"), std::string::npos);
  EXPECT_NE(message(a, a, bp::bridge_hole_area(0.5)).find("bridge_hole_area"), std::string::npos);
  EXPECT_NE(message(a, a, bp::bridge_neck(-1.0)).find("bridge_neck"), std::string::npos);
  Mesh open;
  CGAL_bof::make_partial_model(bof_test::to_mesh<Mesh>(bof_test::jack()), Partial_mode::PLANE, 0.2, open, bp::random_seed(2u));
  const std::string m = message(open, a, bp::bridge_length(0.1));
  EXPECT_NE(m.find("mesh a"), std::string::npos) << m;
  EXPECT_NE(m.find("not closed"), std::string::npos) << m;
  EXPECT_NE(message(a, Mesh(), bp::bridge_length(0.1)).find("mesh b"), std::string::npos);
}

// ---------------------------------------------------------------- fill_holes()

TEST(FillHoles, ClosesACutSphereIntoASphereOfNearlyItsArea)
{
  // A plane cut removes a spherical cap of 20 % of the area; its rim is a circle. A flat patch
  // would give back the disk (0.16 of the sphere's area, 0.96 in all); the faired patch bulges
  // like the cap it replaces.
  const Mesh sphere = bof_test::to_mesh<Mesh>(bof_test::icosphere(4));
  const double full = PMP::area(sphere);
  Mesh faired, flat;
  CGAL_bof::make_partial_model(sphere, Partial_mode::PLANE, 0.2, faired, bp::random_seed(1u));
  flat = faired;
  const std::size_t cut_faces = num_faces(faired);
  const CGAL_bof::Hole_filling_report r = CGAL_bof::fill_holes(faired);
  const CGAL_bof::Hole_filling_report rf = CGAL_bof::fill_holes(flat, bp::fair_holes(false));
  for(const Mesh* m : {&faired, &flat})
  {
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(*m));
    EXPECT_TRUE(CGAL::is_triangle_mesh(*m));
    EXPECT_TRUE(CGAL::is_closed(*m));
    EXPECT_EQ(euler_characteristic(*m), 2) << "a filled sphere is a sphere";
    EXPECT_EQ(number_of_non_manifold_vertices(*m), 0u);
  }
  EXPECT_EQ(r.holes_found, 1u);
  EXPECT_EQ(r.holes_filled, 1u);
  EXPECT_EQ(r.holes_left_open, 0u);
  EXPECT_EQ(r.fairing_failures, 0u);
  EXPECT_EQ(r.faces_added, num_faces(faired) - cut_faces);
  EXPECT_GT(r.vertices_added, 0u) << "the patch is refined to the density of the rim";
  const double a_faired = PMP::area(faired) / full, a_flat = PMP::area(flat) / full;
  EXPECT_NEAR(a_flat, 0.96, 0.01) << "without fairing the patch is the flat disk";
  EXPECT_NEAR(a_faired, 1.0, 0.02) << "the faired patch is close to the cap";
  EXPECT_GT(a_faired, a_flat + 0.02);
  std::cout << "cut sphere: area " << a_flat << " (flat patch), " << a_faired << " (faired) of the sphere's; " << r.summary()
            << std::endl;

  // Polyhedron_3: the same patch.
  Polyhedron ph;
  CGAL_bof::make_partial_model(bof_test::to_mesh<Polyhedron>(bof_test::icosphere(4)), Partial_mode::PLANE, 0.2, ph,
                               bp::random_seed(1u));
  const CGAL_bof::Hole_filling_report rp = CGAL_bof::fill_holes(ph);
  EXPECT_TRUE(CGAL::is_closed(ph));
  EXPECT_EQ(rp.summary(), r.summary());
  EXPECT_NEAR(PMP::area(ph), PMP::area(faired), 1e-9 * full);
}

TEST(FillHoles, LeavesAClosedMeshAndLoopsLongerThanTheLimitAsTheyAre)
{
  Mesh closed = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  const std::size_t n = num_faces(closed);
  const CGAL_bof::Hole_filling_report none = CGAL_bof::fill_holes(closed);
  EXPECT_EQ(none.holes_found, 0u);
  EXPECT_EQ(num_faces(closed), n);
  EXPECT_EQ(none.summary(), "");

  Mesh open;
  CGAL_bof::make_partial_model(bof_test::to_mesh<Mesh>(bof_test::jack()), Partial_mode::PLANE, 0.2, open, bp::random_seed(2u));
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(open, std::back_inserter(cycles));
  ASSERT_GE(cycles.size(), 1u);
  const std::size_t faces_before = num_faces(open);
  const CGAL_bof::Hole_filling_report kept = CGAL_bof::fill_holes(open, bp::maximum_hole_edges(std::size_t(3)));
  EXPECT_EQ(kept.holes_found, cycles.size());
  EXPECT_EQ(kept.holes_left_open, cycles.size());
  EXPECT_EQ(kept.holes_filled, 0u);
  EXPECT_EQ(num_faces(open), faces_before);
  EXPECT_NE(kept.summary().find("left open"), std::string::npos) << kept.summary();
  const CGAL_bof::Hole_filling_report all = CGAL_bof::fill_holes(open);
  EXPECT_EQ(all.holes_filled, cycles.size());
  EXPECT_TRUE(CGAL::is_closed(open));
}
