// Baselines: ShapeDNA, HKS bag of features (and ICC, see the ICC tests below).
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Retrieval/psb_matrix.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "test_meshes.h"

#include <set>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

// A family of shapes with limbs: `shape(i)` differ by the limb lengths.
bof_test::Soup limbed(int i)
{
  bof_test::Soup s = bof_test::icosphere(3);
  const double dirs[4][3] = {{1, 0, 0}, {-0.6, 0.8, 0}, {0, -0.6, -0.8}, {0, 0, 1}};
  for(auto& p : s.points)
  {
    double r = 1;
    for(int k = 0; k < 4; ++k)
    {
      const double c = p[0] * dirs[k][0] + p[1] * dirs[k][1] + p[2] * dirs[k][2];
      if(c > 0.9) r += (0.8 + 0.35 * ((i + k) % 4)) * std::pow((c - 0.9) / 0.1, 0.5);
    }
    for(double& x : p) x *= r;
  }
  return s;
}

CGAL_bof::Laplace_beltrami_eigenbasis basis_of(const bof_test::Soup& s, std::size_t k = 60)
{
  const Mesh tm = bof_test::to_mesh<Mesh>(s);
  return CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(k));
}

} // namespace

TEST(ShapeDNA, IsInvariantToScaleAndRigidMotion)
{
  const bof_test::Soup s = limbed(1);
  const auto a = CGAL_bof::compute_shapedna(basis_of(s));
  const auto b = CGAL_bof::compute_shapedna(basis_of(bof_test::transformed(s, 0.7, {1, 1, 0}, 42.0, {3, 2, 1})));
  const auto c = CGAL_bof::compute_shapedna(basis_of(bof_test::transformed(s, 2.1, {0, 1, 1}, 1e-3, {0, 0, 0})));
  ASSERT_EQ(a.size(), 50);
  EXPECT_LT((a - b).norm() / a.norm(), 1e-9);
  EXPECT_LT((a - c).norm() / a.norm(), 1e-9);
  // Without area normalisation the spectrum scales as 1/s^2.
  const Mesh big = bof_test::to_mesh<Mesh>(bof_test::transformed(s, 0, {0, 0, 1}, 3.0, {0, 0, 0}));
  const auto raw = CGAL_bof::compute_shapedna(
      CGAL_bof::compute_laplace_beltrami_eigenbasis(big, bp::number_of_eigenpairs(60).normalize_area(false)),
      bp::eigenvalue_normalization(CGAL_bof::Eigenvalue_normalization::NONE));
  const auto raw1 = CGAL_bof::compute_shapedna(
      CGAL_bof::compute_laplace_beltrami_eigenbasis(bof_test::to_mesh<Mesh>(s), bp::number_of_eigenpairs(60).normalize_area(false)),
      bp::eigenvalue_normalization(CGAL_bof::Eigenvalue_normalization::NONE));
  EXPECT_LT((raw * 9.0 - raw1).norm() / raw1.norm(), 1e-9);
}

TEST(ShapeDNA, ReweightingDividesEachEigenvalueByItsIndex)
{
  const auto basis = basis_of(limbed(2));
  const auto w = CGAL_bof::compute_shapedna(basis, bp::number_of_eigenvalues(10));
  const auto u = CGAL_bof::compute_shapedna(basis, bp::number_of_eigenvalues(10).eigenvalue_reweighting(false));
  for(int i = 0; i < 10; ++i)
  {
    EXPECT_NEAR(u[i], basis.eigenvalue(std::size_t(i) + 1), 1e-12 * u[i]); // times the area, 1 up to rounding
    EXPECT_DOUBLE_EQ(w[i], u[i] / double(i + 2));
  }
  EXPECT_THROW(CGAL_bof::compute_shapedna(basis, bp::number_of_eigenvalues(60)), CGAL_bof::Invalid_input);
}

TEST(ShapeDNA, ReproducesTheReferenceMatrixOfAnIndependentImplementation)
{
  const std::string ref = bof_test::reference_dir() + "/shapedna_shrec10_nonrigid.matrix";
  const std::string dir = bof_test::data_dir() + "/shrec10_nonrigid";
  if(!bof_test::file_exists(ref) || !bof_test::file_exists(dir + "/shrec10_nonrigid.cla"))
    GTEST_SKIP() << "reference data not found: " << ref;
  const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(dir, "shrec10_nonrigid.cla");
  const Eigen::MatrixXd R = CGAL_bof::read_psb_matrix(ref, ds.number_of_models());
  std::vector<Eigen::VectorXd> d;
  std::vector<char> repaired;
  for(const auto& m : ds.models)
  {
    Mesh tm;
    const auto rep = CGAL_bof::read_triangle_mesh(m.mesh_file, tm);
    // The reference used the raw connectivity; stage 0 repairs non-manifold configurations
    // (T38, T78, T101, T165), so those rows differ by design.
    repaired.push_back(rep.non_manifold_points_duplicated > 0 || rep.invalid_polygons_removed > 0);
    d.push_back(CGAL_bof::compute_shapedna(CGAL_bof::compute_laplace_beltrami_eigenbasis(tm, bp::number_of_eigenpairs(51))));
  }
  std::size_t n_repaired = 0;
  for(char r : repaired) n_repaired += r;
  EXPECT_EQ(n_repaired, 4u);
  double worst = 0;
  for(std::size_t i = 0; i < d.size(); ++i)
    for(std::size_t j = 0; j < d.size(); ++j)
      if(!repaired[i] && !repaired[j])
        worst = std::max(worst, std::abs((d[i] - d[j]).norm() - R(Eigen::Index(i), Eigen::Index(j))) / R.maxCoeff());
  EXPECT_LT(worst, 1e-5); // float32 storage
}

TEST(HksBagOfFeatures, SignatureOfAnIsometricCopyEqualsTheOriginal)
{
  const bof_test::Soup s = limbed(0);
  const auto a = basis_of(s), b = basis_of(bof_test::transformed(s, 1.3, {2, -1, 1}, 5.0, {1, 1, 1}));
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> db = {&a, &b};
  const auto voc = CGAL_bof::build_hks_vocabulary(db, bp::number_of_words(8).samples_per_model(300));
  const Eigen::MatrixXd sa = voc.signatures(a), sb = voc.signatures(b);
  EXPECT_LT((sa - sb).cwiseAbs().maxCoeff() / sa.cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::VectorXd ha = voc.histogram(a);
  EXPECT_NEAR(ha.sum(), 1.0, 1e-12);
  EXPECT_LT((ha - voc.histogram(b)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(HksBagOfFeatures, VocabularyIsDeterministicForASeedAndIndependentOfThreads)
{
  std::vector<CGAL_bof::Laplace_beltrami_eigenbasis> bases;
  for(int i = 0; i < 4; ++i) bases.push_back(basis_of(limbed(i)));
  const auto v1 = CGAL_bof::build_hks_vocabulary(bases, bp::number_of_words(16).random_seed(7u).number_of_threads(std::size_t(1)));
  const auto v2 = CGAL_bof::build_hks_vocabulary(bases, bp::number_of_words(16).random_seed(7u).number_of_threads(std::size_t(2)));
  const auto v3 = CGAL_bof::build_hks_vocabulary(bases, bp::number_of_words(16).random_seed(8u).number_of_threads(std::size_t(2)));
  EXPECT_EQ(v1.words, v2.words);
  EXPECT_NE(v1.words, v3.words);
}

TEST(Baselines, EachMethodRanksAnExactCopyOfTheQueryFirst)
{
  std::vector<bof_test::Soup> shapes;
  for(int i = 0; i < 4; ++i) shapes.push_back(limbed(i));
  shapes.push_back(bof_test::transformed(shapes[2], 0.9, {1, 0, 1}, 2.0, {4, 4, 4})); // copy of 2
  std::vector<CGAL_bof::Laplace_beltrami_eigenbasis> bases;
  for(const auto& s : shapes) bases.push_back(basis_of(s));
  // ShapeDNA
  {
    std::vector<Eigen::VectorXd> d;
    for(const auto& b : bases) d.push_back(CGAL_bof::compute_shapedna(b));
    std::size_t best = 0;
    double bd = 1e300;
    for(std::size_t j = 0; j < d.size(); ++j)
      if(j != 2 && CGAL_bof::Shapedna_distance()(d[2], d[j]) < bd) { bd = CGAL_bof::Shapedna_distance()(d[2], d[j]); best = j; }
    EXPECT_EQ(best, 4u);
    EXPECT_LT(bd, 1e-9 * d[2].norm());
  }
  // HKS bag of features
  {
    const auto voc = CGAL_bof::build_hks_vocabulary(bases, bp::number_of_words(16).samples_per_model(400));
    std::vector<Eigen::VectorXd> h;
    for(const auto& b : bases) h.push_back(voc.histogram(b));
    std::size_t best = 0;
    double bd = 1e300;
    for(std::size_t j = 0; j < h.size(); ++j)
      if(j != 2 && CGAL_bof::L1_histogram_distance()(h[2], h[j]) < bd) { bd = CGAL_bof::L1_histogram_distance()(h[2], h[j]); best = j; }
    EXPECT_EQ(best, 4u);
    EXPECT_LT(bd, 1e-9);
  }
}
