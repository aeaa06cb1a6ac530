// The synthetic default dataset: deterministic, valid meshes, complete listings, near-isometric poses.
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using CGAL_bof::Synthetic_class;

namespace {

std::string scratch(const std::string& name)
{
  const std::string d = bof_test::scratch_dir() + "/synthetic_" + name;
  std::filesystem::remove_all(d);
  return d;
}

std::string file_bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Every property a mesh of the dataset must have; `what` names it in the messages.
void expect_valid_model(const Mesh& tm, const std::string& what)
{
  ASSERT_FALSE(faces(tm).empty()) << what;
  EXPECT_TRUE(CGAL::is_triangle_mesh(tm)) << what;
  EXPECT_TRUE(CGAL::is_closed(tm)) << what;
  std::size_t pinched = 0;
  for(auto v : vertices(tm))
    if(PMP::is_non_manifold_vertex(v, tm)) ++pinched;
  EXPECT_EQ(pinched, 0u) << what;
  auto fcc = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  EXPECT_EQ(PMP::connected_components(tm, fcc), 1u) << what;
  const long euler = long(num_vertices(tm)) - long(num_edges(tm)) + long(num_faces(tm));
  EXPECT_EQ(euler, 2) << what << ": genus 0 expected";
  EXPECT_GE(num_vertices(tm), 1000u) << what;
  EXPECT_LE(num_vertices(tm), 5000u) << what;
  EXPECT_GT(PMP::volume(tm), 0.0) << what << ": outward orientation expected";
  EXPECT_TRUE(PMP::is_outward_oriented(tm)) << what;
}

} // namespace

TEST(SyntheticDataset, SameSeedGivesSameBytesOtherSeedGivesOtherBytes)
{
  CGAL_bof::Synthetic_dataset_options o;
  o.models_per_class = 1;
  o.classes = {Synthetic_class::HAND, Synthetic_class::PLIERS};
  const std::string a = scratch("seed_a"), b = scratch("seed_b"), c = scratch("seed_c");
  const auto da = CGAL_bof::make_synthetic_dataset(a, o);
  // Other order of the classes and two threads: the hand is generated after (or beside) the pliers,
  // so a model must not depend on what was generated before it in the process.
  CGAL_bof::Synthetic_dataset_options ob = o;
  ob.classes = {Synthetic_class::PLIERS, Synthetic_class::HAND};
  ob.number_of_threads = 2;
  const auto db = CGAL_bof::make_synthetic_dataset(b, ob);
  CGAL_bof::Synthetic_dataset_options oc = o;
  oc.seed = 2;
  const auto dc = CGAL_bof::make_synthetic_dataset(c, oc);
  ASSERT_EQ(da.models.size(), 2u);
  ASSERT_EQ(db.models.size(), 2u);
  const std::string hand_a = file_bytes(da.models[0].file), pliers_a = file_bytes(da.models[1].file);
  EXPECT_GT(hand_a.size(), 1000u);
  EXPECT_EQ(hand_a, file_bytes(db.models[1].file));
  EXPECT_EQ(pliers_a, file_bytes(db.models[0].file));
  EXPECT_NE(hand_a, file_bytes(dc.models[0].file));
  EXPECT_NE(pliers_a, file_bytes(dc.models[1].file));
  EXPECT_EQ(file_bytes(da.cla_file), file_bytes(dc.cla_file)); // the listing depends on the classes only
}

TEST(SyntheticDataset, ModelIsTheSameInMemoryTwiceAndForAnyMeshType)
{
  Mesh m1, m2;
  const auto i1 = CGAL_bof::make_synthetic_model(Synthetic_class::SNAKE, 3, 7, m1);
  const auto i2 = CGAL_bof::make_synthetic_model(Synthetic_class::SNAKE, 3, 7, m2);
  ASSERT_EQ(num_vertices(m1), num_vertices(m2));
  ASSERT_EQ(num_faces(m1), num_faces(m2));
  EXPECT_EQ(i1.vertices, num_vertices(m1));
  EXPECT_EQ(i1.faces, num_faces(m1));
  bool same = true;
  for(auto v : vertices(m1))
    same = same && m1.point(v) == m2.point(v);
  EXPECT_TRUE(same);
  EXPECT_EQ(i1.area, i2.area);
  EXPECT_NEAR(PMP::area(m1), i1.area, 1e-9 * i1.area);
  EXPECT_NEAR(PMP::volume(m1), i1.volume, 1e-9 * i1.volume);

  CGAL::Polyhedron_3<K> poly;
  const auto ip = CGAL_bof::make_synthetic_model(Synthetic_class::SNAKE, 3, 7, poly);
  EXPECT_EQ(poly.size_of_vertices(), i1.vertices);
  EXPECT_EQ(poly.size_of_facets(), i1.faces);
  EXPECT_TRUE(poly.is_closed());
  EXPECT_EQ(ip.area, i1.area);
}

TEST(SyntheticDataset, EveryClassGivesClosedManifoldGenusZeroOutwardMeshes)
{
  for(Synthetic_class c : CGAL_bof::all_synthetic_classes())
  {
    Mesh tm;
    const auto info = CGAL_bof::make_synthetic_model(c, 1, 1, tm);
    const std::string what = CGAL_bof::synthetic_class_name(c) + " model 1";
    expect_valid_model(tm, what);
    EXPECT_FALSE(PMP::does_self_intersect(tm)) << what;
    EXPECT_EQ(info.vertices, num_vertices(tm));
    EXPECT_GT(info.volume, 0.0);
    // the limb tips lie on the surface: each is near a vertex of the mesh
    for(const auto& t : info.extremities)
    {
      double best = 1e300;
      for(auto v : vertices(tm))
      {
        const auto& p = tm.point(v);
        best = std::min(best, distance(t, {p.x(), p.y(), p.z()}));
      }
      EXPECT_LT(best, 2 * info.radius_bound) << what;
    }
  }
}

TEST(SyntheticDataset, ClassesHaveDifferentLimbTopologies)
{
  // The number of extremities (limb tips) differs between every two classes.
  const std::map<Synthetic_class, std::size_t> expected = {
      {Synthetic_class::QUADRUPED, 8}, {Synthetic_class::HUMANOID, 5}, {Synthetic_class::SNAKE, 2},
      {Synthetic_class::PLIERS, 4},    {Synthetic_class::OCTOPUS, 9},  {Synthetic_class::HAND, 6},
      {Synthetic_class::BIRD, 7}};
  std::set<std::size_t> counts;
  for(Synthetic_class c : CGAL_bof::all_synthetic_classes())
  {
    Mesh tm;
    const auto info = CGAL_bof::make_synthetic_model(c, 0, 1, tm, bp::target_number_of_vertices(std::size_t(1200)));
    EXPECT_EQ(info.extremities.size(), expected.at(c)) << CGAL_bof::synthetic_class_name(c);
    counts.insert(info.extremities.size());
    EXPECT_GE(num_vertices(tm), 0.75 * 1200 - 1) << CGAL_bof::synthetic_class_name(c);
    EXPECT_LE(num_vertices(tm), 1.35 * 1200 + 1) << CGAL_bof::synthetic_class_name(c);
  }
  EXPECT_EQ(counts.size(), CGAL_bof::all_synthetic_classes().size());
  // names round-trip
  for(Synthetic_class c : CGAL_bof::all_synthetic_classes())
    EXPECT_EQ(CGAL_bof::synthetic_class_from_name(CGAL_bof::synthetic_class_name(c)), c);
}

TEST(SyntheticDataset, TwoPosesOfOneModelAreNearIsometricButDifferentShapes)
{
  for(Synthetic_class c : CGAL_bof::all_synthetic_classes())
  {
    const std::string what = CGAL_bof::synthetic_class_name(c);
    Mesh a, b;
    const auto ia = CGAL_bof::make_synthetic_model(c, 2, 1, a, bp::pose_index(std::size_t(2)));
    const auto ib = CGAL_bof::make_synthetic_model(c, 2, 1, b, bp::pose_index(std::size_t(3)));
    EXPECT_EQ(ia.pose_index, 2u);
    EXPECT_EQ(ib.pose_index, 3u);
    // near-isometry: same limbs, so nearly the same area
    EXPECT_NEAR(ib.area / ia.area, 1.0, 0.10) << what;
    // different pose: some distance between two limb tips changes by more than 10% of sqrt(area)
    ASSERT_EQ(ia.extremities.size(), ib.extremities.size());
    double change = 0;
    for(std::size_t i = 0; i < ia.extremities.size(); ++i)
      for(std::size_t j = i + 1; j < ia.extremities.size(); ++j)
        change = std::max(change, std::abs(distance(ia.extremities[i], ia.extremities[j]) -
                                           distance(ib.extremities[i], ib.extremities[j])));
    EXPECT_GT(change, 0.1 * std::sqrt(ia.area)) << what;
  }
  // another model of a class has other proportions (about +-10%): other area
  Mesh m0, m1;
  const auto i0 = CGAL_bof::make_synthetic_model(Synthetic_class::HUMANOID, 0, 1, m0);
  const auto i1 = CGAL_bof::make_synthetic_model(Synthetic_class::HUMANOID, 1, 1, m1);
  EXPECT_GT(std::abs(i1.area / i0.area - 1.0), 0.005);
  EXPECT_LT(std::abs(i1.area / i0.area - 1.0), 0.5);
}

TEST(SyntheticDataset, RestPoseIsTheSkeletonAsDesigned)
{
  Mesh tm;
  const auto info = CGAL_bof::make_synthetic_model(Synthetic_class::SNAKE, 0, 1, tm,
                                                   bp::pose_index(CGAL_bof::synthetic_rest_pose));
  ASSERT_EQ(info.extremities.size(), 2u);
  // a straight snake along x: head and tail tip on the x axis
  for(const auto& t : info.extremities)
  {
    EXPECT_NEAR(t[1], 0.0, 1e-6);
    EXPECT_NEAR(t[2], 0.0, 1e-6);
  }
  EXPECT_GT(info.extremities[0][0], 0.5);
  EXPECT_LT(info.extremities[1][0], -0.5);
}

TEST(SyntheticDataset, ClaAndCsvListEveryFileClassByClass)
{
  const std::string dir = scratch("listing");
  std::filesystem::create_directories(dir + "/meshes");
  bof_test::write_text(dir + "/meshes/S99.off", "stale");
  bof_test::write_text(dir + "/meshes/keep.off", "not ours");
  CGAL_bof::Synthetic_dataset_options o;
  o.models_per_class = 2;
  o.classes = {Synthetic_class::SNAKE, Synthetic_class::PLIERS, Synthetic_class::HUMANOID};
  o.seed = 5;
  o.target_number_of_vertices = 1200;
  std::size_t calls = 0;
  o.progress = [&calls](std::size_t done, std::size_t total, const std::string&) {
    ++calls;
    EXPECT_LE(done, total);
  };
  const auto ds = CGAL_bof::make_synthetic_dataset(dir, o);
  EXPECT_EQ(calls, 6u);
  EXPECT_FALSE(bof_test::file_exists(dir + "/meshes/S99.off"));
  EXPECT_TRUE(bof_test::file_exists(dir + "/meshes/keep.off"));
  ASSERT_EQ(ds.models.size(), 6u);
  EXPECT_EQ(ds.class_names, (std::vector<std::string>{"snake", "pliers", "humanoid"}));

  // .cla: "PSB 1", "numClasses numModels", blank, then "name 0 count" + ids, blank between classes
  std::ifstream cla(ds.cla_file);
  ASSERT_TRUE(cla.good()) << ds.cla_file;
  std::vector<std::string> lines;
  for(std::string l; std::getline(cla, l);) lines.push_back(l);
  const std::vector<std::string> expected = {"PSB 1", "3 6", "",       "snake 0 2", "0", "1", "",
                                             "pliers 0 2", "2", "3", "", "humanoid 0 2", "4", "5"};
  EXPECT_EQ(lines, expected);

  std::ifstream csv(ds.csv_file);
  std::vector<std::string> rows;
  for(std::string l; std::getline(csv, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], "model,class");
  for(std::size_t i = 0; i < 6; ++i)
  {
    const auto& e = ds.models[i];
    EXPECT_EQ(e.id, std::to_string(i));
    EXPECT_EQ(e.stem, "S" + e.id);
    EXPECT_EQ(rows[i + 1], e.stem + "," + e.class_name);
    EXPECT_EQ(std::filesystem::path(e.file).filename().string(), e.stem + ".off");
    // the file is the model of make_synthetic_model() (up to the 9 digits of the file)
    Mesh from_file, in_memory;
    ASSERT_TRUE(CGAL::IO::read_OFF(e.file, from_file)) << e.file;
    const auto info = CGAL_bof::make_synthetic_model(o.classes[i / 2], i % 2, o.seed, in_memory,
                                                     bp::target_number_of_vertices(std::size_t(1200)));
    ASSERT_EQ(num_vertices(from_file), info.vertices) << e.file;
    ASSERT_EQ(num_faces(from_file), info.faces) << e.file;
    EXPECT_EQ(info.vertices, e.info.vertices);
    double worst = 0;
    auto vf = vertices(from_file).begin();
    for(auto v : vertices(in_memory))
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(in_memory.point(v), from_file.point(*vf++))));
    EXPECT_LT(worst, 1e-8) << e.file;
  }
  EXPECT_TRUE(bof_test::file_exists(dir + "/stats.tsv"));
  EXPECT_TRUE(bof_test::file_exists(dir + "/SOURCE.md"));
}

TEST(SyntheticDataset, BadOptionsAreInvalidInput)
{
  Mesh tm;
  EXPECT_THROW(CGAL_bof::make_synthetic_model(Synthetic_class::SNAKE, 0, 1, tm,
                                              bp::target_number_of_vertices(std::size_t(10))),
               CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::synthetic_class_from_name("dragon"), CGAL_bof::Invalid_input);
  const std::string dir = scratch("bad");
  CGAL_bof::Synthetic_dataset_options o;
  o.models_per_class = 0;
  EXPECT_THROW(CGAL_bof::make_synthetic_dataset(dir, o), CGAL_bof::Invalid_input);
  o.models_per_class = 1;
  o.classes.clear();
  EXPECT_THROW(CGAL_bof::make_synthetic_dataset(dir, o), CGAL_bof::Invalid_input);
  o.classes = {Synthetic_class::SNAKE, Synthetic_class::SNAKE};
  EXPECT_THROW(CGAL_bof::make_synthetic_dataset(dir, o), CGAL_bof::Invalid_input);
  // an output folder below a regular file cannot be created
  std::filesystem::create_directories(dir);
  bof_test::write_text(dir + "/a_file", "x");
  o.classes = {Synthetic_class::SNAKE};
  try
  {
    CGAL_bof::make_synthetic_dataset(dir + "/a_file/out", o);
    ADD_FAILURE() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("a_file"), std::string::npos) << e.what();
  }
}

TEST(SyntheticDataset, AModelThatCannotBeWrittenIsAnErrorAtTheCallerForOneTwoAndEightThreads)
{
  CGAL_bof::Synthetic_dataset_options o;
  o.models_per_class = 2;
  o.classes = {Synthetic_class::SNAKE, Synthetic_class::PLIERS};
  o.target_number_of_vertices = 1000;
  for(unsigned threads : {1u, 2u, 8u})
  {
    const std::string dir = scratch("unwritable_" + std::to_string(threads));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/meshes/S2.off"); // a folder where the first pliers goes
    o.number_of_threads = threads;
    bof_test::expect_invalid_input([&] { CGAL_bof::make_synthetic_dataset(dir, o); },
                                   {"S2.off", "cannot open the file for writing"});
  }
}

TEST(SyntheticDataset, WholeDefaultSetIsValid)
{
  // The embedded default (all classes x 6 models, seed 1), as the benchmark generates it.
  const std::string dir = scratch("default");
  CGAL_bof::Synthetic_dataset_options o;
  o.number_of_threads = 0;
  const auto ds = CGAL_bof::make_synthetic_dataset(dir, o);
  ASSERT_EQ(ds.models.size(), 6 * CGAL_bof::all_synthetic_classes().size());
  ASSERT_GE(ds.class_names.size(), 5u);
  for(const auto& e : ds.models)
  {
    Mesh tm;
    ASSERT_TRUE(CGAL::IO::read_OFF(e.file, tm)) << e.file;
    expect_valid_model(tm, e.file);
    EXPECT_NEAR(PMP::area(tm), e.info.area, 1e-6 * e.info.area) << e.file;
  }
  std::cout << "[ info     ] default set: " << ds.models.size() << " models in " << ds.seconds << " s\n";
}

// Issue 3: the number of curves per level is pose invariant (within one curve on most levels),
// and the feature points land near the limb tips.
TEST(SyntheticDataset, CurvesPerLevelAndFeaturePointsArePoseInvariant)
{
  std::size_t levels_total = 0, levels_within_one = 0;
  for(Synthetic_class c : CGAL_bof::all_synthetic_classes())
  {
    std::vector<std::size_t> counts[2];
    for(std::size_t pose = 0; pose < 2; ++pose)
    {
      Mesh tm;
      const auto info = CGAL_bof::make_synthetic_model(c, 0, 1, tm, bp::pose_index(pose));
      const auto rep = CGAL_bof::prepare_triangle_mesh(tm);
      std::vector<CGAL_bof::Closed_curve_3> curves;
      std::vector<Mesh::Vertex_index> fp;
      CGAL_bof::Level_curve_statistics st;
      CGAL_bof::extract_shape_curves(tm, std::back_inserter(curves),
                                     bp::curve_statistics(&st).feature_points_output(std::back_inserter(fp)));
      counts[pose] = st.curves_per_level;
      EXPECT_GE(fp.size(), 2u);
      // every limb tip but at most one has a feature point within 0.1 (the mesh has unit area)
      std::size_t missed = 0;
      for(const auto& e : info.extremities)
      {
        const K::Point_3 t(rep.scale_factor * (e[0] - rep.translation[0]), rep.scale_factor * (e[1] - rep.translation[1]),
                           rep.scale_factor * (e[2] - rep.translation[2]));
        double best = 1e9;
        for(auto v : fp) best = std::min(best, std::sqrt(CGAL::squared_distance(t, tm.point(v))));
        if(best > 0.1) ++missed;
      }
      EXPECT_LE(missed, 1u) << CGAL_bof::synthetic_class_name(c) << " pose " << pose << ": " << fp.size()
                            << " feature points for " << info.extremities.size() << " tips";
    }
    for(std::size_t l = 0; l < counts[0].size(); ++l)
    {
      ++levels_total;
      const long d = long(counts[0][l]) - long(counts[1][l]);
      if(d >= -1 && d <= 1) ++levels_within_one;
    }
  }
  const double fraction = double(levels_within_one) / double(levels_total);
  std::cout << "levels with the same number of curves (+-1) in two poses: " << fraction << std::endl;
  EXPECT_GE(fraction, 0.8);
}
