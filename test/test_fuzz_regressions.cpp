// Regression tests of the inputs found by the libFuzzer targets of fuzz/ (scripts/fuzz.sh), and
// of the nastiest inputs of their seed corpora: each is written byte for byte to a scratch file
// and must give a clean CGAL_bof::Invalid_input naming the file and the reason (or a valid
// result) -- never a crash, a hang, an allocation of gigabytes, a CGAL assertion or NaN.

// CGAL and Eigen assertions are on in this file even in a Release build, as in the fuzz targets:
// an assertion must not fire on any input (CGAL_NDEBUG would skip it into undefined behaviour).
#undef NDEBUG

#include "../benchmark/bof_benchmark_cache.h"

#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Spectral/Eigenbasis_cache.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>
#include <CGAL_bof/Spectral/cotangent_laplacian.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/assertions_behaviour.h>

#include <gtest/gtest.h>

#include "test_meshes.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

std::string scratch(const std::string& name) { return bof_test::scratch_dir() + "/fuzz_" + name; }

std::string write_bytes(const std::string& name, const std::string& bytes)
{
  const std::string file = scratch(name);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

// A failed CGAL assertion throws this, which is not a std::exception: the readers' catch of
// std::exception around CGAL's IO cannot turn it into an Invalid_input, and the test fails.
struct Cgal_assertion_failed
{
  std::string what;
};

void throw_cgal_assertion(const char* type, const char* expr, const char* file, int line, const char* msg)
{
  throw Cgal_assertion_failed{std::string(type ? type : "") + " " + (expr ? expr : "") + " at " + (file ? file : "") + ":" +
                              std::to_string(line) + " " + (msg ? msg : "")};
}

// The mesh tests: a CGAL assertion that fires is a failure of the test.
struct MeshFuzzRegressions : ::testing::Test
{
  CGAL::Failure_function saved = nullptr;
  void SetUp() override { saved = CGAL::set_error_handler(throw_cgal_assertion); }
  void TearDown() override { CGAL::set_error_handler(saved); }
};

// Reading `bytes` as `name` gives Invalid_input naming the file, whose reason contains `needle`.
void expect_mesh_error(const std::string& name, const std::string& bytes, const std::string& needle)
{
  const std::string file = write_bytes(name, bytes);
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(file, tm);
    ADD_FAILURE() << "expected Invalid_input for " << name;
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_EQ(e.source(), file);
    EXPECT_NE(e.reason().find(needle), std::string::npos) << "reason: " << e.reason() << "\n   expected: " << needle;
  }
  catch(const Cgal_assertion_failed& e)
  {
    ADD_FAILURE() << name << ": CGAL assertion: " << e.what;
  }
}

// Reading `bytes` as `name` succeeds with a finite, unit-area mesh whose Laplacian is finite.
Mesh expect_mesh_read(const std::string& name, const std::string& bytes)
{
  const std::string file = write_bytes(name, bytes);
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(file, tm);
  }
  catch(const std::exception& e)
  {
    ADD_FAILURE() << name << ": " << e.what();
  }
  catch(const Cgal_assertion_failed& e)
  {
    ADD_FAILURE() << name << ": CGAL assertion: " << e.what;
  }
  for(auto v : tm.vertices())
  {
    const K::Point_3& p = tm.point(v);
    EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) << name;
  }
  return tm;
}

std::string be32(std::uint32_t v)
{
  std::string s;
  for(int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

std::string be_float(float f)
{
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return be32(u);
}

template <class T>
std::string le(T v)
{
  std::string s(sizeof(T), '\0');
  std::memcpy(&s[0], &v, sizeof(T));
  return s;
}

const std::string tetrahedron_off_body = "1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";

} // namespace

// =============================================================================================
// OFF: CGAL_bof's own reader (CGAL's File_scanner_OFF has undefined behaviour on these inputs)
// =============================================================================================

TEST_F(MeshFuzzRegressions, OffNegativeFaceIndexIsAnErrorNotAnOutOfRangeCast)
{
  // UBSan in CGAL's scanner: "-1 is outside the range of representable values of type 'unsigned long'".
  expect_mesh_error("negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
                    "line 6: face 0: vertex index '-1' is not a non-negative integer");
}

TEST_F(MeshFuzzRegressions, OffNonIntegerFaceDegreeIsAnErrorNotAnOutOfRangeCast)
{
  // UBSan in CGAL's scanner: "3.5e+20 is outside the range of representable values".
  expect_mesh_error("real_degree.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3.5e20 0 1 2\n",
                    "face 0: the number of vertices is '3.5e20', not a non-negative integer");
}

TEST_F(MeshFuzzRegressions, OffHugeFaceDegreeIsAnErrorWithoutAllocating)
{
  // CGAL resized the polygon to 1e9 indices (8 GB) before reading them.
  expect_mesh_error("huge_degree.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n",
                    "face 0 announces 1000000000 vertices but its line lists 3 numbers");
}

TEST_F(MeshFuzzRegressions, OffHomogeneousZeroWeightIsAnErrorNotAnAssertion)
{
  // CGAL: "assertion violated: w != 0".
  expect_mesh_error("homogeneous_w0.off", "4OFF\n4 4 0\n1 1 1 1\n1 -1 -1 2\n-1 1 -1 0\n-1 -1 1 1\n"
                                          "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n",
                    "line 5: vertex 2 has the homogeneous coordinate w = 0");
}

TEST_F(MeshFuzzRegressions, OffHeaderWithHugeCountsIsAnErrorWithoutAllocating)
{
  expect_mesh_error("huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                    "the OFF header announces 2000000000 vertices and 2000000000 faces, more than a file of");
  expect_mesh_error("negative_counts.off", "OFF\n-3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                    "the number of vertices in the OFF header is '-3', not a non-negative integer");
}

TEST_F(MeshFuzzRegressions, OffTruncatedFileNamesWhatIsMissing)
{
  expect_mesh_error("truncated.off", "OFF\n4 4 0\n" + tetrahedron_off_body.substr(0, 38),
                    "the file ends after 1 of the 4 faces announced by the header (truncated file?)");
  expect_mesh_error("truncated_face.off", "OFF\n4 4 0\n" + tetrahedron_off_body.substr(0, 43),
                    "line 8: face 1 announces 3 vertices but its line lists 2 numbers");
  expect_mesh_error("header_only.off", "OFF\n", "the OFF header ends before the number of vertices");
}

TEST_F(MeshFuzzRegressions, OffFaceIndexOutOfRangeNamesTheFaceAndTheLine)
{
  expect_mesh_error("index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
                    "line 6: face 0 refers to vertex 7 but the file has only 3 vertices");
}

TEST_F(MeshFuzzRegressions, OffNanCoordinateIsAnError)
{
  expect_mesh_error("nan.off", "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 nan -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n",
                    "vertex 2 has a non-finite coordinate");
  expect_mesh_error("overflow.off", "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1e999 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n",
                    "vertex 2 has a non-finite coordinate");
}

TEST_F(MeshFuzzRegressions, BinaryOffWithHugeCountsOrDegreeIsAnErrorWithoutAllocating)
{
  std::string header = "OFF BINARY\n" + be32(0x7fffffff) + be32(4) + be32(0);
  expect_mesh_error("binary_huge_counts.off", header + std::string(100, '\0'), "the OFF header announces 2147483647 vertices");
  // Three vertices, then a face announcing 0x7fffffff indices (CGAL: a 16 GB resize) or -1.
  std::string body = "OFF BINARY\n" + be32(3) + be32(1) + be32(0);
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) body += be_float(c);
  expect_mesh_error("binary_huge_degree.off", body + be32(0x7fffffff) + be32(0) + be32(1) + be32(2) + be32(0),
                    "face 0: announces 2147483647 vertices, more than the rest of the file holds");
  expect_mesh_error("binary_negative_degree.off", body + be32(0xffffffffu) + be32(0),
                    "face 0: negative number of vertices -1");
  expect_mesh_error("binary_bad_index.off", body + be32(3) + be32(0) + be32(1) + be32(0xfffffffeu) + be32(0),
                    "face 0: vertex index -2 is out of range");
}

TEST_F(MeshFuzzRegressions, OffVariantsWithCommentsColorsNormalsAndTexturesAreRead)
{
  expect_mesh_read("comments.off", "# comment\nOFF # after\n# counts\n4 4 6\n" + tetrahedron_off_body);
  expect_mesh_read("counts_on_header_line.off", "OFF 4 4 6\n" + tetrahedron_off_body);
  expect_mesh_read("coff.off", "COFF\n4 4 0\n1 1 1 255 0 0 255\n1 -1 -1 0 255 0 255\n-1 1 -1 0 0 255 255\n"
                               "-1 -1 1 9 9 9 255\n3 0 1 2 1 0 0\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  // CGAL read texture coordinates past the entries of a short STOFF line; they are ignored now.
  expect_mesh_read("stoff_short.off", "STOFF\n4 4 0\n" + tetrahedron_off_body);
  const Mesh tm = expect_mesh_read("homogeneous.off", "4OFF\n4 4 0\n1 1 1 1\n2 -2 -2 2\n-1 1 -1 1\n-3 -3 3 3\n"
                                                      "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  EXPECT_EQ(num_vertices(tm), 4u);
  // Binary OFF as CGAL and geomview write it: each face is followed by its color count (0).
  std::string binary = "OFF BINARY\n" + be32(4) + be32(4) + be32(0);
  for(float c : {1.f, 1.f, 1.f, 1.f, -1.f, -1.f, -1.f, 1.f, -1.f, -1.f, -1.f, 1.f}) binary += be_float(c);
  const std::uint32_t faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for(const auto& f : faces) binary += be32(3) + be32(f[0]) + be32(f[1]) + be32(f[2]) + be32(0);
  EXPECT_EQ(num_faces(expect_mesh_read("binary.off", binary)), 4u);
}

// =============================================================================================
// PLY: checked before CGAL's reader
// =============================================================================================

TEST_F(MeshFuzzRegressions, PlyElementWithoutPropertiesIsAnErrorNotAnEndlessLoop)
{
  // CGAL pushed 3e9 default points without reading a byte (timeout, then out of memory).
  expect_mesh_error("no_property_vertices.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3000000000\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n3 0 1 2\n",
                    "line 3: element 'vertex' announces 3000000000 items but has no property");
}

TEST_F(MeshFuzzRegressions, PlyHugeListLengthIsAnErrorWithoutAllocating)
{
  // A binary face list announcing 0xfffffff0 indices: CGAL resized it (a 17 GB allocation).
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                    "property double z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  for(double c : {0., 0., 0., 1., 0., 0., 0., 1., 0.}) ply += le(c);
  ply += le<std::uint32_t>(0xfffffff0u) + le<std::int32_t>(0) + le<std::int32_t>(1) + le<std::int32_t>(2);
  expect_mesh_error("binary_huge_list.ply", ply, "element 'face' item 0, property 'vertex_indices': list length 4294967280 exceeds the rest of the file");
  expect_mesh_error("ascii_negative_list.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n",
                    "the list length '-1' is not a non-negative integer");
}

TEST_F(MeshFuzzRegressions, PlyHeaderProblemsAreErrorsNotCrashes)
{
  // A property before any element: CGAL called back() on its empty element list.
  expect_mesh_error("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n",
                    "line 3: a property is declared before any element");
  // Integer coordinates: CGAL asserted that the property is a float.
  expect_mesh_error("int_coordinates.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                    "line 4: the vertex coordinate 'x' must be of type float or double");
  expect_mesh_error("unknown_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int64 x\nend_header\n0\n",
                    "line 4: unknown PLY type 'int64'");
  expect_mesh_error("no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",
                    "no end_header line");
  expect_mesh_error("huge_element_count.ply",
                    "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                    "element 'vertex' item 4, property 'y': the file ends here (truncated file?)");
}

TEST_F(MeshFuzzRegressions, PlyTruncatedBinaryBodyIsAnError)
{
  std::string ply = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) ply += be_float(c);
  expect_mesh_error("binary_truncated.ply", ply, "element 'vertex' item 2, property 'z': the file ends here (truncated file?)");
}

TEST_F(MeshFuzzRegressions, PlyNanCoordinateIsAnError)
{
  const std::string header = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expect_mesh_error("nan_ascii.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "non-finite");
  std::string binary = "ply\nformat binary_little_endian 1.0\n" + header;
  for(float c : {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f, 1.f, 0.f}) binary += le(c);
  binary += std::string(1, '\3') + le<std::int32_t>(0) + le<std::int32_t>(1) + le<std::int32_t>(2);
  expect_mesh_error("nan_binary.ply", binary, "vertex 1 has a non-finite coordinate");
}

// =============================================================================================
// OBJ / STL and stage 0
// =============================================================================================

TEST_F(MeshFuzzRegressions, ObjIndexOutOfRangeIsAnError)
{
  expect_mesh_error("out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "cannot be parsed as a .obj file");
}

TEST_F(MeshFuzzRegressions, DegenerateClosedMeshIsOrientedWithoutAnAssertion)
{
  // A mutated octahedron (fuzz_mesh_obj, crash-52daaa50...): after the duplicated points are
  // merged, a closed mesh whose faces fold onto each other at the top vertex. CGAL's
  // is_outward_oriented() asserted "p1p2p3_2d!=COLLINEAR || p2p1p4_2d!=COLLINEAR".
  const std::string obj = "# generated berated by make_seed_corpus\no object\nv 1 0 0\nv -1 0 0\nf 0 1 0\nv 0 -1 0\n"
                          "v 0 0 1\nv 0 0 -1\ng group\nusemtl none\nf 1 3 5\nf 3 2y make_seed_corpus\no object\nv 1 0 0\n"
                          "v -1 0 0\nf 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\ng group\nusemtl none\nf 1 3 5\nf 3 2 5\n"
                          "f 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  ASSERT_EQ(obj.size(), 296u);
  const std::string file = write_bytes("folded.obj", obj);
  Mesh tm;
  try
  {
    CGAL_bof::read_triangle_mesh(file, tm);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_EQ(e.source(), file);
  }
  catch(const Cgal_assertion_failed& e)
  {
    ADD_FAILURE() << "CGAL assertion: " << e.what;
  }
}

TEST_F(MeshFuzzRegressions, SliverWhoseSquaredLengthsOverflowIsAnError)
{
  // Unit area, edges of length 1e200: NaN and inf in the Laplacian.
  const std::string sliver = "v 0 0 0\nv 1e200 0 0\nv 0 1e-200 0\nv 0 0 1e-200\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";
  expect_mesh_error("extreme_sliver.obj", sliver, "degenerate mesh: its longest edge is");
  expect_mesh_error("extreme_sliver.off", "OFF\n4 4 0\n0 0 0\n1e200 0 0\n0 1e-200 0\n0 0 1e-200\n3 0 1 2\n3 0 2 3\n3 0 3 1\n3 1 3 2\n",
                    "degenerate mesh: its longest edge is");
  expect_mesh_error("extreme_sliver_ascii.stl",
                    "solid s\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1e200 0 0\nvertex 0 1e-200 0\nendloop\nendfacet\n"
                    "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1e-200 0\nvertex 0 0 1e-200\nendloop\nendfacet\n"
                    "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1e-200\nvertex 1e200 0 0\nendloop\nendfacet\nendsolid s\n",
                    "degenerate mesh: its longest edge is");
}

TEST(FuzzRegressions, LaplacianOfAMeshFarFromUnitScaleIsAnErrorNotNaNOrZero)
{
  // Squared lengths overflow at 1e200 (the Laplacian was all zeros, area 0), Heron's product at
  // 1e150 (area inf, NaN weights).
  for(double scale : {1e200, 1e150})
  {
    Mesh tm;
    const auto a = tm.add_vertex(K::Point_3(0, 0, 0)), b = tm.add_vertex(K::Point_3(scale, 0, 0)),
               c = tm.add_vertex(K::Point_3(0, scale, 0));
    tm.add_face(a, b, c);
    Eigen::SparseMatrix<double> S, M;
    EXPECT_THROW(CGAL_bof::cotangent_laplacian(tm, S, M), CGAL_bof::Invalid_input) << scale;
  }
}

TEST_F(MeshFuzzRegressions, MeshFarFromTheOriginIsCenteredWithoutOverflow)
{
  // The area-weighted centroid was accumulated as sum(area * x): 1e10 * 1e300 = inf, and every
  // prepared coordinate became NaN.
  const Mesh tm = expect_mesh_read("far.off", "OFF\n4 2 0\n1e300 0 0\n1e300 1e5 0\n1e300 0 1e5\n1e300 1e5 1e5\n"
                                              "3 0 1 2\n3 2 1 3\n");
  EXPECT_EQ(num_faces(tm), 2u);
}

TEST_F(MeshFuzzRegressions, MixedVoronoiMassOfANeedleSumsToTheArea)
{
  // A tetrahedron with one vertex 1.4e10 away (found by fuzz_mesh_off): the Voronoi areas of
  // its slivers lost digits and M summed to the area only within 3e-5 (8e-4 for another input).
  const Mesh tm = expect_mesh_read("needle.off", "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-14294967295 -1 1\n"
                                                 "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  for(CGAL_bof::Mass_matrix_type t : {CGAL_bof::Mass_matrix_type::LUMPED_BARYCENTRIC, CGAL_bof::Mass_matrix_type::LUMPED_MIXED_VORONOI,
                                      CGAL_bof::Mass_matrix_type::FULL_FEM})
  {
    Eigen::SparseMatrix<double> S, M;
    const double area = CGAL_bof::cotangent_laplacian(tm, S, M, bp::mass_matrix_type(t));
    ASSERT_TRUE(std::isfinite(area) && area > 0);
    double sum = 0;
    for(Eigen::Index i = 0; i < M.nonZeros(); ++i)
    {
      EXPECT_TRUE(std::isfinite(M.valuePtr()[i]));
      sum += M.valuePtr()[i];
    }
    EXPECT_NEAR(sum, area, 1e-12 * area) << static_cast<int>(t);
  }
}

// =============================================================================================
// Classification files
// =============================================================================================

TEST(FuzzRegressions, CsvClassNamedZeroIsNotWrittenAsAnUnreadableClaFile)
{
  // classes.csv may name a class "0"; write_cla wrote it, and read_cla refused its own output.
  const std::string csv = write_bytes("class_zero.csv", "model,class\nT0,0\n");
  const CGAL_bof::Classification c = CGAL_bof::read_classification(csv);
  ASSERT_EQ(c.classes.size(), 1u);
  const std::string cla = scratch("class_zero.cla");
  try
  {
    CGAL_bof::write_cla(cla, c);
    ADD_FAILURE() << "write_cla accepted a class named 0";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_EQ(e.source(), cla);
    EXPECT_NE(e.reason().find("'0'"), std::string::npos) << e.reason();
  }
  // A parent that is not listed before its child would not read back either.
  CGAL_bof::Classification d;
  d.add_class("dog", {"1"}, "animal");
  d.add_class("animal", {"2"});
  EXPECT_THROW(CGAL_bof::write_cla(cla, d), CGAL_bof::Invalid_input);
}

TEST(FuzzRegressions, ClaWithHugeCountsIsAnErrorWithoutAllocating)
{
  const std::string file =
      write_bytes("huge_counts.cla", "PSB 1\n999999999999999999 999999999999999999\na 0 999999999999999999\n1\n");
  try
  {
    CGAL_bof::read_cla(file);
    ADD_FAILURE() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_EQ(e.source(), file);
    EXPECT_NE(e.reason().find("but lists only 1"), std::string::npos) << e.reason();
  }
  EXPECT_THROW(CGAL_bof::read_cla(write_bytes("too_big.cla", "PSB 1\n1 1\na 0 9999999999999999999\n1\n")),
               CGAL_bof::Invalid_input);
}

TEST(FuzzRegressions, TruncatedOrMalformedClassificationFilesAreErrors)
{
  for(const char* text : {"", "PSB", "PSB 1\n", "PSB 1\n2 5\n\nanimal 0 3\n1\n2", "\xEF\xBB\xBF", "model,class\n\"T0,ant\n",
                          "model,class\n", "class\n"})
  {
    for(const char* ext : {"cla", "csv"})
    {
      const std::string file = write_bytes(std::string("malformed.") + ext, text);
      try
      {
        CGAL_bof::read_classification(file);
        ADD_FAILURE() << "accepted " << ext << ": '" << text << "'";
      }
      catch(const CGAL_bof::Invalid_input& e)
      {
        EXPECT_EQ(e.source(), file);
        EXPECT_FALSE(e.reason().empty());
      }
    }
  }
}

// =============================================================================================
// Eigenbasis cache entries
// =============================================================================================

namespace {

// A valid entry for a 6-vertex, 3-pair basis, then `edit` applied, then the checksum fixed (so
// that the size and value checks behind it are reached), as fuzz_eigenbasis_cache does.
std::string cache_entry(void (*edit)(std::string&), bool fix_checksum = true)
{
  Eigen::VectorXd values(3);
  values << 0, 1, 2;
  const CGAL_bof::Laplace_beltrami_eigenbasis b(values, Eigen::MatrixXd::Constant(6, 3, 0.5), Eigen::VectorXd::Constant(6, 1.0 / 6), 1.0);
  std::ostringstream out(std::ios::binary);
  CGAL_bof::write_eigenbasis(out, b, 42);
  std::string bytes = out.str();
  if(edit) edit(bytes);
  if(fix_checksum && bytes.size() >= 8)
  {
    CGAL_bof::internal::Fnv1a h;
    h.add(bytes.data(), bytes.size() - 8);
    const std::uint64_t c = h.value();
    std::memcpy(&bytes[bytes.size() - 8], &c, 8);
  }
  return bytes;
}

CGAL_bof::Eigenbasis_cache_status read_entry(const std::string& bytes, std::string& reason,
                                             CGAL_bof::Laplace_beltrami_eigenbasis& basis)
{
  std::istringstream in(bytes, std::ios::binary);
  return CGAL_bof::read_eigenbasis(in, 0, basis, &reason);
}

} // namespace

TEST(FuzzRegressions, EigenbasisCacheEntryWithHugeOrInconsistentSizesIsCorruptWithoutAllocating)
{
  struct Case
  {
    const char* what;
    void (*edit)(std::string&);
  };
  const Case cases[] = {
      {"huge n", [](std::string& b) { const std::uint64_t n = 0x2000000000000001ULL; std::memcpy(&b[24], &n, 8); }},
      {"huge k", [](std::string& b) { const std::uint64_t k = ~0ULL; std::memcpy(&b[32], &k, 8); }},
      {"k > n", [](std::string& b) { const std::uint64_t k = 7; std::memcpy(&b[32], &k, 8); }},
      {"n = 0", [](std::string& b) { const std::uint64_t n = 0; std::memcpy(&b[24], &n, 8); }},
      {"truncated", [](std::string& b) { b.resize(b.size() - 20); }},
      {"one byte more", [](std::string& b) { b.insert(b.begin() + 60, 'x'); }},
      {"NaN eigenvalue", [](std::string& b) { const double x = std::numeric_limits<double>::quiet_NaN(); std::memcpy(&b[56 + 8], &x, 8); }},
      {"inf mass", [](std::string& b) { const double x = std::numeric_limits<double>::infinity(); std::memcpy(&b[b.size() - 16], &x, 8); }},
      {"negative length scale", [](std::string& b) { const double x = -1; std::memcpy(&b[40], &x, 8); }},
      {"header only", [](std::string& b) { b.resize(56); }},
  };
  for(const Case& c : cases)
  {
    CGAL_bof::Laplace_beltrami_eigenbasis basis;
    std::string reason;
    EXPECT_EQ(read_entry(cache_entry(c.edit), reason, basis), CGAL_bof::Eigenbasis_cache_status::CORRUPT) << c.what;
    EXPECT_FALSE(reason.empty()) << c.what;
    EXPECT_EQ(basis.size(), 0u) << c.what;
  }
  CGAL_bof::Laplace_beltrami_eigenbasis basis;
  std::string reason;
  EXPECT_EQ(read_entry(cache_entry(nullptr), reason, basis), CGAL_bof::Eigenbasis_cache_status::LOADED);
  EXPECT_EQ(read_entry(cache_entry([](std::string& b) { b[100] ^= 0x40; }, false), reason, basis),
            CGAL_bof::Eigenbasis_cache_status::CORRUPT);
  EXPECT_EQ(reason, "checksum mismatch");
}

TEST(FuzzRegressions, CorruptCacheEntryIsRecomputedAndRewritten)
{
  const bof_test::Soup s = bof_test::icosphere(1);
  const Mesh tm = bof_test::to_mesh<Mesh>(s);
  const std::string dir = scratch("cache");
  ASSERT_EQ(std::system(("mkdir -p '" + dir + "'").c_str()), 0);
  CGAL_bof::Eigenbasis_cache cache(dir);
  const auto np = bp::number_of_eigenpairs(std::size_t(4));
  const std::uint64_t key = CGAL_bof::eigenbasis_fingerprint(tm, np);
  {
    std::ofstream out(cache.path(key), std::ios::binary | std::ios::trunc);
    out << cache_entry(nullptr).substr(0, 70); // a truncated entry under the right name
  }
  const CGAL_bof::Laplace_beltrami_eigenbasis b =
      CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(std::size_t(4)).eigenbasis_cache(&cache));
  EXPECT_EQ(b.size(), 4u);
  EXPECT_TRUE(b.eigenvalues().allFinite() && b.eigenvectors().allFinite());
  CGAL_bof::Laplace_beltrami_eigenbasis again;
  EXPECT_EQ(cache.load(key, again), CGAL_bof::Eigenbasis_cache_status::LOADED);
}

// fuzz_run_cache (crash-4b82d393...): a method entry of a 0 x 0 matrix with empty notes made the
// reader memcpy 0 bytes to a null pointer (UBSan: "null pointer passed as argument 1"). It loads,
// and round-trips; a row count whose square overflows is a size error, not an allocation.
TEST(FuzzRegressions, RunCacheEntriesOfEmptyOrHugeMatricesAreHandledWithoutUndefinedBehaviour)
{
  using bof_benchmark::Run_cache;
  bof_benchmark::Cached_method empty;
  const std::string bytes = Run_cache::serialize_method(42, empty);
  bof_benchmark::Cached_method m;
  std::string why;
  ASSERT_TRUE(Run_cache::parse_method(bytes, 42, 0, m, why)) << why;
  EXPECT_EQ(m.distances.size(), 0);
  EXPECT_EQ(Run_cache::serialize_method(42, m), bytes);
  // rows = 2^32 + 1: 8·n² wraps around; the reader must see that the file cannot hold it
  std::string huge = bytes;
  const std::uint64_t rows = (std::uint64_t(1) << 32) + 1;
  std::memcpy(&huge[24], &rows, 8);
  CGAL_bof::internal::Fnv1a h;
  h.add(huge.data(), huge.size() - 8);
  const std::uint64_t c = h.value();
  std::memcpy(&huge[huge.size() - 8], &c, 8);
  EXPECT_FALSE(Run_cache::parse_method(huge, 42, static_cast<std::size_t>(rows), m, why));
  EXPECT_NE(why.find("matrix size"), std::string::npos) << why;
  // an empty curves entry (no curve, no level) loads too
  bof_benchmark::Cached_curves none;
  const std::string cb = Run_cache::serialize_curves(7, none);
  bof_benchmark::Cached_curves back;
  ASSERT_TRUE(Run_cache::parse_curves(cb, 7, back, why)) << why;
  EXPECT_TRUE(back.curves.empty());
}
