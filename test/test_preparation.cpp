// Stage 0: reading and preparing meshes; every kind of bad input has a defined outcome.
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Preparation/simplify_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "test_meshes.h"

#include <cmath>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

std::string scratch(const std::string& name) { return bof_test::scratch_dir() + "/" + name; }

// Expects read_triangle_mesh to throw Invalid_input whose message names the file and contains `needle`.
void expect_invalid(const std::string& file, const std::string& needle)
{
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(file, tm);
    ADD_FAILURE() << "expected Invalid_input for " << file;
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(e.source(), file);
  }
}

std::string off_of(const bof_test::Soup& s)
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << s.points.size() << ' ' << s.triangles.size() << " 0\n";
  for(const auto& p : s.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& t : s.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

} // namespace

TEST(ReadTriangleMesh, GoodMeshIsCenteredAndScaledToUnitArea)
{
  const std::string f = scratch("sphere.off");
  bof_test::write_off(bof_test::transformed(bof_test::icosphere(2), 0.3, {1, 0, 0}, 7.0, {3, 4, 5}), f);
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(f, tm);
  EXPECT_EQ(r.vertices, 162u);
  EXPECT_EQ(r.faces, 320u);
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(tm), 1.0, 1e-12);
  EXPECT_NEAR(r.scale_factor, 1.0 / std::sqrt(r.original_area), 1e-15);
  EXPECT_NEAR(r.translation[0], 3.0, 1e-9);
  double cx = 0;
  for(auto v : vertices(tm)) cx += tm.point(v).x();
  EXPECT_NEAR(cx / 162, 0.0, 1e-9);
  EXPECT_EQ(r.summary(), "");
}

TEST(ReadTriangleMesh, MissingFileIsAClearError) { expect_invalid(scratch("does_not_exist.off"), "cannot open"); }

TEST(ReadTriangleMesh, EmptyFileIsAClearError)
{
  bof_test::write_text(scratch("empty.off"), "");
  expect_invalid(scratch("empty.off"), "empty");
}

TEST(ReadTriangleMesh, UnknownExtensionIsAClearError)
{
  bof_test::write_text(scratch("mesh.xyz"), "1 2 3\n");
  expect_invalid(scratch("mesh.xyz"), "unsupported file extension");
}

TEST(ReadTriangleMesh, TruncatedFileIsAClearError)
{
  const std::string text = off_of(bof_test::icosphere(1));
  bof_test::write_text(scratch("truncated.off"), text.substr(0, text.size() / 2));
  expect_invalid(scratch("truncated.off"), "truncated");
}

TEST(ReadTriangleMesh, HeaderAnnouncingTooManyElementsIsRejectedWithoutAllocating)
{
  bof_test::write_text(scratch("huge.off"), "OFF\n2000000000 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_invalid(scratch("huge.off"), "announces");
}

TEST(ReadTriangleMesh, NonFiniteCoordinateIsAClearError)
{
  bof_test::Soup s = bof_test::icosphere(1);
  std::string text = off_of(s);
  const std::size_t line_start = text.find('\n', text.find('\n') + 1) + 1; // first vertex line
  text.replace(line_start, text.find('\n', line_start) - line_start, "nan 0 0");
  bof_test::write_text(scratch("nan.off"), text);
  expect_invalid(scratch("nan.off"), "non-finite");
}

TEST(ReadTriangleMesh, FaceIndexOutOfRangeIsAClearError)
{
  bof_test::write_text(scratch("badindex.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(scratch("badindex.off"), tm);
    ADD_FAILURE() << "expected an error";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find(scratch("badindex.off")), std::string::npos);
  }
}

TEST(ReadTriangleMesh, QuadFacesAreTriangulated)
{
  // A cube made of 6 quads.
  bof_test::write_text(scratch("quads.off"),
                       "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                       "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n");
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("quads.off"), tm);
  EXPECT_EQ(r.polygons_triangulated, 6u);
  EXPECT_EQ(num_faces(tm), 12u);
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm));
  EXPECT_TRUE(CGAL::is_closed(tm));
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(tm), 1.0, 1e-12);
}

TEST(ReadTriangleMesh, NonConvexPolygonIsTriangulatedInside)
{
  // An L-shaped hexagon: a fan from vertex 0 would cover the notch; ear clipping must not.
  bof_test::write_text(scratch("lshape.obj"),
                       "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("lshape.obj"), tm, bp::normalize_area(false).center_mesh(false));
  EXPECT_EQ(num_faces(tm), 4u);
  EXPECT_NEAR(r.original_area, 3.0, 1e-12);
}

TEST(ReadTriangleMesh, SeveralComponentsKeepTheLargestAndReportTheOthers)
{
  bof_test::Soup a = bof_test::icosphere(2);
  const bof_test::Soup b = bof_test::transformed(bof_test::icosphere(1, 0.2), 0, {0, 0, 1}, 1, {5, 0, 0});
  const std::size_t offset = a.points.size();
  for(const auto& p : b.points) a.points.push_back(p);
  for(const auto& t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  bof_test::write_off(a, scratch("two.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("two.off"), tm);
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.components_dropped, 1u);
  EXPECT_EQ(r.faces_dropped, 80u);
  EXPECT_EQ(num_vertices(tm), 162u);
  EXPECT_NE(r.summary().find("components dropped"), std::string::npos);
}

TEST(ReadTriangleMesh, IsolatedVerticesAreRemoved)
{
  std::string text = off_of(bof_test::icosphere(1));
  // add two unused vertices at the end of the vertex block
  bof_test::Soup s = bof_test::icosphere(1);
  s.points.push_back({9, 9, 9});
  s.points.push_back({-9, 9, 9});
  bof_test::write_off(s, scratch("isolated.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("isolated.off"), tm);
  EXPECT_EQ(r.isolated_vertices_removed, 2u);
  EXPECT_EQ(num_vertices(tm), 42u);
}

TEST(ReadTriangleMesh, DuplicatedVerticesAreMergedSoTheMeshIsClosed)
{
  // Every triangle gets its own three vertices (a "triangle soup" file).
  const bof_test::Soup s = bof_test::icosphere(1);
  bof_test::Soup t;
  for(const auto& f : s.triangles)
  {
    const std::size_t o = t.points.size();
    for(int k = 0; k < 3; ++k) t.points.push_back(s.points[f[k]]);
    t.triangles.push_back({o, o + 1, o + 2});
  }
  bof_test::write_off(t, scratch("soup.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("soup.off"), tm);
  EXPECT_EQ(r.duplicate_points_merged, 3 * 80u - 42u);
  EXPECT_EQ(num_vertices(tm), 42u);
  EXPECT_TRUE(CGAL::is_closed(tm));
}

TEST(ReadTriangleMesh, ZeroAreaFacesAreKeptAndCounted)
{
  bof_test::Soup s = bof_test::grid(4);
  s.points[6] = {0.5 * (s.points[5][0] + s.points[11][0]), 0.5 * (s.points[5][1] + s.points[11][1]), 0};
  bof_test::write_off(s, scratch("degenerate.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("degenerate.off"), tm);
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_EQ(num_faces(tm), 32u);
  EXPECT_GT(r.boundary_edges, 0u);
}

TEST(ReadTriangleMesh, NonManifoldEdgeIsSplitIntoAManifoldMesh)
{
  // Three triangles sharing the edge (0, 1).
  bof_test::write_text(scratch("fin.off"),
                       "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("fin.off"), tm, bp::keep_largest_component(false));
  EXPECT_GT(r.non_manifold_points_duplicated, 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
  EXPECT_EQ(num_faces(tm), 3u);
}

TEST(ReadTriangleMesh, InconsistentOrientationIsRepaired)
{
  bof_test::Soup s = bof_test::icosphere(2);
  for(std::size_t f = 0; f < s.triangles.size(); f += 3) std::swap(s.triangles[f][0], s.triangles[f][1]);
  bof_test::write_off(s, scratch("flipped.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("flipped.off"), tm);
  EXPECT_EQ(r.polygons_reoriented, (s.triangles.size() + 2) / 3);
  EXPECT_TRUE(CGAL::is_closed(tm));
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(tm));
  EXPECT_EQ(num_vertices(tm), 162u);
}

TEST(ReadTriangleMesh, InwardOrientedClosedMeshIsReversed)
{
  bof_test::Soup s = bof_test::icosphere(2);
  for(auto& f : s.triangles) std::swap(f[0], f[1]);
  bof_test::write_off(s, scratch("inward.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("inward.off"), tm);
  EXPECT_TRUE(r.orientation_reversed);
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(tm));
}

TEST(ReadTriangleMesh, BoundaryStripIsAValidMeshWithBoundary)
{
  // A strip of 2 x 10 triangles: all vertices on the boundary.
  bof_test::Soup s;
  for(int i = 0; i <= 10; ++i)
  {
    s.points.push_back({double(i), 0, 0});
    s.points.push_back({double(i), 1, 0});
  }
  for(std::size_t i = 0; i < 10; ++i)
  {
    s.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 3});
    s.triangles.push_back({2 * i, 2 * i + 3, 2 * i + 1});
  }
  bof_test::write_off(s, scratch("strip.off"));
  Mesh tm;
  const auto r = CGAL_bof::read_triangle_mesh(scratch("strip.off"), tm);
  EXPECT_EQ(r.boundary_edges, 22u);
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(tm), 1.0, 1e-12);
}

TEST(ReadTriangleMesh, OnlyDegeneratePolygonsIsAClearError)
{
  bof_test::write_text(scratch("allbad.off"), "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 1 1\n");
  expect_invalid(scratch("allbad.off"), "no valid face");
}

TEST(ReadTriangleMesh, ZeroTotalAreaIsAClearError)
{
  bof_test::write_text(scratch("flat.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 2\n");
  expect_invalid(scratch("flat.off"), "area");
}

TEST(ReadTriangleMesh, PlyObjAndStlAreRead)
{
  const bof_test::Soup s = bof_test::icosphere(1);
  {
    std::ofstream out(scratch("s.obj"));
    for(const auto& p : s.points) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for(const auto& t : s.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  {
    std::ofstream out(scratch("s.ply"));
    out << "ply\nformat ascii 1.0\nelement vertex " << s.points.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.precision(17);
    for(const auto& p : s.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for(const auto& t : s.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  {
    std::ofstream out(scratch("s.stl"));
    out.precision(17);
    out << "solid s\n";
    for(const auto& t : s.triangles)
    {
      out << "facet normal 0 0 0\nouter loop\n";
      for(int k = 0; k < 3; ++k) out << "vertex " << s.points[t[k]][0] << ' ' << s.points[t[k]][1] << ' ' << s.points[t[k]][2] << '\n';
      out << "endloop\nendfacet\n";
    }
    out << "endsolid s\n";
  }
  for(const char* f : {"s.obj", "s.ply", "s.stl"})
  {
    Mesh tm;
    CGAL_bof::read_triangle_mesh(scratch(f), tm);
    EXPECT_EQ(num_vertices(tm), 42u) << f;
    EXPECT_EQ(num_faces(tm), 80u) << f;
    EXPECT_TRUE(CGAL::is_closed(tm)) << f;
  }
}

TEST(PrepareTriangleMesh, PolygonalMeshInMemoryIsRefusedWithAReason)
{
  Mesh tm;
  auto v0 = tm.add_vertex(K::Point_3(0, 0, 0)), v1 = tm.add_vertex(K::Point_3(1, 0, 0));
  auto v2 = tm.add_vertex(K::Point_3(1, 1, 0)), v3 = tm.add_vertex(K::Point_3(0, 1, 0));
  tm.add_face(v0, v1, v2, v3);
  try
  {
    CGAL_bof::prepare_triangle_mesh(tm);
    FAIL() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("4 vertices"), std::string::npos) << e.what();
  }
}

TEST(PrepareTriangleMesh, EmptyMeshIsRefused)
{
  Mesh tm;
  EXPECT_THROW(CGAL_bof::prepare_triangle_mesh(tm), CGAL_bof::Invalid_input);
}

TEST(ReadTriangleMesh, RealMeshesWithKnownDefectsAreRepaired)
{
  const std::string dir = bof_test::data_dir() + "/shrec10_nonrigid/meshes";
  if(!bof_test::file_exists(dir + "/T37.off")) GTEST_SKIP() << "data not found: " << dir;
  {
    // T37: closed and manifold but with inconsistently oriented faces.
    Mesh tm;
    const auto r = CGAL_bof::read_triangle_mesh(dir + "/T37.off", tm);
    EXPECT_GT(r.polygons_reoriented, 0u);
    EXPECT_TRUE(CGAL::is_closed(tm));
    EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(tm));
  }
  {
    // T78: 4 non-manifold edges; the result must be a valid manifold mesh.
    Mesh tm;
    const auto r = CGAL_bof::read_triangle_mesh(dir + "/T78.off", tm);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(tm));
    std::cout << "T78: " << r.summary() << std::endl;
  }
}

// ------------------------------------------------------------------ simplification (issue 19)

TEST(SimplifyTriangleMesh, ReachesTheTargetAndKeepsUnitAreaAndAConsistentReport)
{
  // A sphere of radius 3 centred at (5, -2, 1), 2,562 vertices.
  bof_test::Soup s = bof_test::icosphere(4, 3.0);
  for(auto& p : s.points)
  {
    p[0] += 5;
    p[1] -= 2;
    p[2] += 1;
  }
  Mesh tm = bof_test::to_mesh<Mesh>(s);
  CGAL_bof::Mesh_preparation_report report = CGAL_bof::prepare_triangle_mesh(tm);
  ASSERT_EQ(report.vertices, 2562u);
  const std::size_t removed = CGAL_bof::simplify_triangle_mesh(tm, 500, &report);
  EXPECT_EQ(removed, 2562u - tm.number_of_vertices());
  EXPECT_NEAR(double(tm.number_of_vertices()), 500.0, 10.0);
  EXPECT_EQ(report.vertices, tm.number_of_vertices());
  EXPECT_EQ(report.faces, tm.number_of_faces());
  EXPECT_EQ(report.vertices_before_simplification, 2562u);
  EXPECT_NE(report.summary().find("simplified from 2562 to"), std::string::npos) << report.summary();
  EXPECT_TRUE(CGAL::is_closed(tm));
  EXPECT_NEAR(CGAL::Polygon_mesh_processing::area(tm), 1.0, 1e-12);
  // prepared = scale_factor · (original − translation): the centre and the radius come back.
  const double pi = 3.14159265358979;
  EXPECT_NEAR(report.scale_factor, 1.0 / (3.0 * std::sqrt(4 * pi)), 0.02 * report.scale_factor); // area 4π r²
  EXPECT_NEAR(report.translation[0], 5.0, 0.01);
  EXPECT_NEAR(report.translation[1], -2.0, 0.01);
  EXPECT_NEAR(report.translation[2], 1.0, 0.01);
  for(auto v : tm.vertices()) // on the sphere of unit area, within the chord error of the coarser mesh
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(tm.point(v), K::Point_3(0, 0, 0))), 1.0 / std::sqrt(4 * pi), 0.01);
}

TEST(SimplifyTriangleMesh, DoesNothingWhenOffOrAlreadySmallAndRefusesTooSmallATarget)
{
  Mesh tm = bof_test::to_mesh<Mesh>(bof_test::icosphere(3));
  CGAL_bof::prepare_triangle_mesh(tm);
  const std::size_t n = tm.number_of_vertices();
  EXPECT_EQ(CGAL_bof::simplify_triangle_mesh(tm, 0), 0u);
  EXPECT_EQ(CGAL_bof::simplify_triangle_mesh(tm, n), 0u);
  EXPECT_EQ(tm.number_of_vertices(), n);
  EXPECT_THROW(CGAL_bof::simplify_triangle_mesh(tm, 99), CGAL_bof::Invalid_input);
}
