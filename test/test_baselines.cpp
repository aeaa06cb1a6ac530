// Baselines: ShapeDNA, HKS bag of features (and ICC, see the ICC tests below).
#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Baselines/icc_distance.h>
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Curve_distance/internal/synthetic_closed_curves.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Retrieval/psb_matrix.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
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

TEST(HksBagOfFeatures, TimeScalesStartAtOneEndAtTheRangeAndGrowByAtMostTenPercent)
{
  EXPECT_EQ(CGAL_bof::hks_time_scales(1.0), std::vector<double>{1.0});
  for(double range : {1.05, 1.3, 1.5, 2.0, 10.0})
  {
    const std::vector<double> s = CGAL_bof::hks_time_scales(range);
    ASSERT_GE(s.size(), 2u);
    EXPECT_EQ(s.front(), 1.0);
    EXPECT_NEAR(s.back(), range, 1e-12 * range);
    for(std::size_t i = 1; i < s.size(); ++i)
    {
      EXPECT_GT(s[i], s[i - 1]);
      EXPECT_LE(s[i] / s[i - 1], 1.1 + 1e-12);
    }
  }
  bof_test::expect_invalid_input([] { CGAL_bof::hks_time_scales(0.9); }, {"time-scale range must be a finite number >= 1"});
  bof_test::expect_invalid_input([] { CGAL_bof::hks_time_scales(std::numeric_limits<double>::quiet_NaN()); },
                                 {"time-scale range"});
}

// A basis whose eigenvalues are those of `b` divided by c has at time c·t the signatures `b` has
// at t: the search over the time scale makes the two models identical, in either order.
TEST(HksBagOfFeatures, TimeScaleSearchMakesAModelWithSlowerDiffusionIdenticalToTheOriginal)
{
  const auto a = basis_of(limbed(0)), other = basis_of(limbed(2));
  const double c = 1.3;
  const CGAL_bof::Laplace_beltrami_eigenbasis slow(a.eigenvalues() / c, a.eigenvectors(), a.mass(), a.length_scale());
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> db = {&a, &other};
  const auto voc = CGAL_bof::build_hks_vocabulary(db, bp::number_of_words(8).samples_per_model(300));
  EXPECT_LT((voc.histogram(slow, c) - voc.histogram(a)).cwiseAbs().maxCoeff(), 1e-9);
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> three = {&a, &slow, &other};
  const Eigen::MatrixXd plain = CGAL_bof::compute_hks_distance_matrix(three, voc);
  const Eigen::MatrixXd searched = CGAL_bof::compute_hks_distance_matrix(three, voc, bp::time_scale_range(c));
  EXPECT_GT(plain(0, 1), 0.05); // without the search the slower copy is a different model
  EXPECT_LT(searched(0, 1), 1e-9);
  EXPECT_EQ(searched, searched.transpose());
  EXPECT_GT(searched(0, 2), 0.05); // the search does not make different models equal
  EXPECT_LE(searched(0, 2), plain(0, 2));
  // No search: the plain L1 distance of the histograms.
  EXPECT_NEAR(plain(0, 2), (voc.histogram(a) - voc.histogram(other)).lpNorm<1>(), 1e-12);
}

// b = 0.8 a + 0.2 r with r disjoint from a: b is a plus a removed part of a fifth of the area.
TEST(HksBagOfFeatures, PartialToleranceForgivesTheMissingPartByItsWeight)
{
  Eigen::VectorXd a(4), r(4);
  a << 0.5, 0.5, 0, 0;
  r << 0, 0, 1, 0;
  const Eigen::VectorXd b = 0.8 * a + 0.2 * r;
  const std::vector<Eigen::VectorXd> ha = {a}, hb = {b};
  CGAL_bof::Hks_scale_search_distance d;
  EXPECT_NEAR(d(ha, hb), 0.4, 1e-12); // L1
  d.tolerance = 1;
  EXPECT_NEAR(d(ha, hb), 0.0, 1e-12);
  EXPECT_NEAR(d(hb, ha), 0.0, 1e-12);
  d.tolerance = 0.5;
  EXPECT_NEAR(d(ha, hb), 0.1, 1e-12); // (1 - 0.8)(1 - 0.5)
  // Disjoint histograms stay at the largest distance less what α can forgive: never below 0.
  Eigen::VectorXd e(4);
  e << 0, 0, 0, 1;
  EXPECT_NEAR(d({a}, {e}), 2 - 0.4 - 0.5 * 0.4, 1e-12); // α = 0.6: ‖0.6 a − e‖₁ = 1.6, minus 0.5 · 0.4
  bof_test::expect_invalid_input([&] { d({}, hb); }, {"HKS distance", "same size"});
  bof_test::expect_invalid_input([&] { d({Eigen::VectorXd::Zero(3)}, hb); }, {"HKS distance", "same size"});
  bof_test::expect_invalid_input([&] { CGAL_bof::compute_hks_distance_matrix(std::vector<CGAL_bof::Laplace_beltrami_eigenbasis>{},
                                                                              CGAL_bof::Hks_vocabulary(), bp::partial_tolerance(2.0)); },
                                 {"partial tolerance must be in [0, 1]"});
}

TEST(ShapeDNA, NanEigenvalueIsAnErrorNotADescriptor)
{
  const auto basis = basis_of(limbed(1));
  Eigen::VectorXd values = basis.eigenvalues();
  values[4] = std::numeric_limits<double>::quiet_NaN();
  const CGAL_bof::Laplace_beltrami_eigenbasis bad(values, basis.eigenvectors(), basis.mass(), basis.length_scale());
  bof_test::expect_numerical_error([&] { CGAL_bof::compute_shapedna(bad); }, {"ShapeDNA: an entry of the descriptor is NaN at index 3"});
  Eigen::VectorXd d = CGAL_bof::compute_shapedna(basis);
  const Eigen::VectorXd e = d;
  d[0] = std::numeric_limits<double>::infinity();
  bof_test::expect_numerical_error([&] { CGAL_bof::Shapedna_distance()(d, e); }, {"ShapeDNA distance", "+inf"});
}

TEST(HksBagOfFeatures, NanEigenvectorEntryIsAnErrorNotAHistogram)
{
  const auto a = basis_of(limbed(0)), b = basis_of(limbed(1));
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> db = {&a, &b};
  const auto voc = CGAL_bof::build_hks_vocabulary(db, bp::number_of_words(8).samples_per_model(300));
  Eigen::MatrixXd vectors = b.eigenvectors();
  vectors(17, 3) = std::numeric_limits<double>::quiet_NaN();
  const CGAL_bof::Laplace_beltrami_eigenbasis bad(b.eigenvalues(), vectors, b.mass(), b.length_scale());
  // The log of max(signature, 1e-300) would otherwise turn the NaN into a number.
  bof_test::expect_numerical_error([&] { voc.histogram(bad); }, {"heat kernel signatures", "NaN at (17, 0)"});
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bad_db = {&a, &bad};
  bof_test::expect_numerical_error([&] { CGAL_bof::build_hks_vocabulary(bad_db, bp::number_of_words(8).samples_per_model(300)); },
                                   {"heat kernel signatures", "NaN"});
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

// ------------------------------------------------------------------------------------------------
// ICC (indexed closed curves), Baselines/icc_distance.h

namespace {

const double half_pi = 1.57079632679489661923;

typedef std::vector<CGAL_bof::Closed_curve_3> Curves;

// A curve distance whose values are known by hand: the difference of the `length` fields.
struct Length_difference
{
  double operator()(const CGAL_bof::Closed_curve_3& a, const CGAL_bof::Closed_curve_3& b) const
  {
    return std::abs(a.length - b.length);
  }
};

CGAL_bof::Closed_curve_3 tagged_curve(int level, double length)
{
  CGAL_bof::Closed_curve_3 c = CGAL_bof::internal::ellipse_curve(1.0, 0.5).closed_curve(16);
  c.level = level;
  c.length = length;
  return c;
}

// A model of smooth random level-curve-like loops: `per_level[l]` curves at level l + 1.
Curves random_model(unsigned seed, const std::vector<int>& per_level)
{
  CGAL_bof::internal::Random rng(seed);
  Curves out;
  for(std::size_t l = 0; l < per_level.size(); ++l)
    for(int k = 0; k < per_level[l]; ++k)
    {
      CGAL_bof::Closed_curve_3 c = CGAL_bof::internal::random_level_curve(rng, int((l + std::size_t(k)) % 3)).closed_curve(100);
      c.level = int(l) + 1;
      out.push_back(c);
    }
  return out;
}

// Spearman's rank correlation (ties get their mean rank).
double spearman(const std::vector<double>& x, const std::vector<double>& y)
{
  auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> o(v.size());
    std::iota(o.begin(), o.end(), std::size_t(0));
    std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for(std::size_t i = 0; i < o.size();)
    {
      std::size_t j = i;
      while(j + 1 < o.size() && v[o[j + 1]] == v[o[i]]) ++j;
      for(std::size_t k = i; k <= j; ++k) r[o[k]] = 0.5 * double(i + j);
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / double(rx.size());
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / double(ry.size());
  double sxy = 0, sxx = 0, syy = 0;
  for(std::size_t i = 0; i < rx.size(); ++i)
  {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

std::vector<double> upper_triangle(const Eigen::MatrixXd& D)
{
  std::vector<double> v;
  for(Eigen::Index i = 0; i < D.rows(); ++i)
    for(Eigen::Index j = i + 1; j < D.cols(); ++j) v.push_back(D(i, j));
  return v;
}

// The curves of the 25 models of shrec10_subset25 (extracted once per process), or nothing when
// the data is absent.
struct Subset25
{
  std::vector<Curves> curves;
  std::vector<std::string> labels;
};

const Subset25& subset25()
{
  static const Subset25 s = [] {
    Subset25 r;
    const std::string dir = bof_test::data_dir() + "/shrec10_subset25";
    if(!bof_test::file_exists(dir + "/shrec10_subset25.cla")) return r;
    const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(dir);
    r.curves.resize(ds.number_of_models());
    CGAL_bof::internal::parallel_for(ds.number_of_models(), 2, [&](std::size_t i) {
      Mesh tm;
      CGAL_bof::extract_shape_curves_from_file(ds.models[i].mesh_file, tm, std::back_inserter(r.curves[i]));
    });
    for(const auto& m : ds.models) r.labels.push_back(ds.class_names[m.class_index]);
    return r;
  }();
  return s;
}

} // namespace

TEST(IccDistance, HandMadeModelsGiveTheHandComputedValueWithThePenaltyWeightedByItsLevels)
{
  // A: level 1 {1, 3}, level 2 {2};  B: level 1 {1.5}, level 3 {4}. Levels 2 and 3 are empty on
  // one side; no model has level 4 or more (those levels do not count).
  const Curves A = {tagged_curve(1, 1.0), tagged_curve(2, 2.0), tagged_curve(1, 3.0)};
  const Curves B = {tagged_curve(3, 4.0), tagged_curve(1, 1.5)};
  // NEAREST, level 1: A→B (0.5 + 1.5)/2 = 1, B→A 0.5, d_1 = 0.75; D = (0.75 + 2p)/3.
  const auto nearest = bp::curve_distance(Length_difference());
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, nearest), (0.75 + 2 * half_pi) / 3, 1e-15);
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, bp::curve_distance(Length_difference()).empty_level_penalty(0.3)),
              (0.75 + 0.6) / 3, 1e-15);
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, bp::curve_distance(Length_difference()).empty_level_penalty(0.0)), 0.25, 1e-15);
  // OPTIMAL_ASSIGNMENT, level 1: 1.5 ↔ 1 (0.5), 3 unmatched (p), d_1 = (0.5 + p)/2.
  const auto optimal = bp::curve_distance(Length_difference()).curve_matching(CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT);
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, optimal), ((0.5 + half_pi) / 2 + 2 * half_pi) / 3, 1e-15);
  // The class, and pointers to curves, give the same values.
  std::vector<const CGAL_bof::Closed_curve_3*> pa = {&A[0], &A[1], &A[2]};
  const CGAL_bof::Icc_distance<Length_difference> icc(Length_difference(), CGAL_bof::Icc_curve_matching::NEAREST, 0.3);
  EXPECT_NEAR(icc(pa, B), (0.75 + 0.6) / 3, 1e-15);
  // A model without curves: every level of the other is unmatched.
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, Curves(), nearest), half_pi, 1e-15);
  EXPECT_EQ(CGAL_bof::compute_icc_distance(Curves(), Curves(), nearest), 0.0);
  // The matrix (EXACT is the default for a curve distance other than the elastic one).
  const Eigen::MatrixXd D = CGAL_bof::compute_icc_distance_matrix(std::vector<Curves>{A, B, Curves()}, nearest);
  EXPECT_NEAR(D(0, 1), (0.75 + 2 * half_pi) / 3, 1e-15);
  EXPECT_NEAR(D(0, 2), half_pi, 1e-15);
  EXPECT_NEAR(D(1, 2), half_pi, 1e-15);
  EXPECT_THROW(CGAL_bof::compute_icc_distance(A, B, bp::curve_distance(Length_difference()).empty_level_penalty(-1.0)),
               CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::compute_icc_distance_matrix(std::vector<Curves>{A, B},
                                                     bp::curve_distance(Length_difference())
                                                         .icc_distance_mode(CGAL_bof::Icc_distance_mode::TANGENT_APPROXIMATION)),
               CGAL_bof::Invalid_input);
}

TEST(IccDistance, NanCurveDistanceIsAnErrorNotASkippedCurveOrAStalledAssignment)
{
  // A NaN length makes Length_difference NaN for the pairs of that curve: the nearest matching
  // would skip them, and the assignment, with a row of NaN costs, would never find a free column.
  const Curves A = {tagged_curve(1, 1.0), tagged_curve(1, 2.0), tagged_curve(2, 2.0)};
  const Curves B = {tagged_curve(1, std::numeric_limits<double>::quiet_NaN()), tagged_curve(2, 2.5)};
  for(auto matching : {CGAL_bof::Icc_curve_matching::NEAREST, CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT})
  {
    const auto np = bp::curve_distance(Length_difference()).curve_matching(matching);
    bof_test::expect_numerical_error([&] { CGAL_bof::compute_icc_distance(A, B, np); },
                                     {"ICC: a curve distance of a level", "NaN at (0, 0)"});
    bof_test::expect_numerical_error([&] { CGAL_bof::compute_icc_distance_matrix(std::vector<Curves>{A, B}, np); }, {"ICC"});
  }
}

TEST(IccDistance, LevelsThatNeitherModelHasDoNotCount)
{
  const Curves A = {tagged_curve(1, 1.0), tagged_curve(2, 2.0)};
  const Curves B = {tagged_curve(1, 1.25), tagged_curve(2, 2.5)};
  Curves C = A;
  C.push_back(tagged_curve(7, 1.0));
  const auto np = bp::curve_distance(Length_difference());
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, np), (0.25 + 0.5) / 2, 1e-15);
  const Eigen::MatrixXd D2 = CGAL_bof::compute_icc_distance_matrix(std::vector<Curves>{A, B}, np);
  const Eigen::MatrixXd D3 = CGAL_bof::compute_icc_distance_matrix(std::vector<Curves>{A, B, C}, np);
  EXPECT_EQ(D2(0, 1), D3(0, 1));
  EXPECT_NEAR(D3(0, 2), half_pi / 3, 1e-15); // levels 1, 2 at 0, level 7 only in C
}

TEST(IccDistance, ElasticIccEqualsTheMeanOverLevelsOfTheElasticCurveDistances)
{
  // Level 1: one curve each; level 2: two curves in A, one in B; level 3: only in B.
  const Curves all = random_model(11, {2, 3, 1});
  const Curves A = {all[0], all[2], all[3]};
  const Curves B = {all[1], all[4], all[5]};
  const CGAL_bof::Elastic_closed_curve_distance d;
  const double d1 = d(all[0], all[1]);
  const double d2 = 0.5 * ((d(all[2], all[4]) + d(all[3], all[4])) / 2 + std::min(d(all[2], all[4]), d(all[3], all[4])));
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B), (d1 + d2 + half_pi) / 3, 1e-12);
  const Eigen::MatrixXd D = CGAL_bof::compute_icc_distance_matrix(
      std::vector<Curves>{A, B}, bp::icc_distance_mode(CGAL_bof::Icc_distance_mode::EXACT).number_of_threads(std::size_t(1)));
  EXPECT_NEAR(D(0, 1), (d1 + d2 + half_pi) / 3, 1e-12);
}

TEST(IccDistance, ModelIsAtDistanceZeroFromItselfAndFromACopy)
{
  const Curves A = random_model(3, {1, 2, 3, 1});
  const Curves B = random_model(4, {2, 1, 1, 2});
  EXPECT_LT(CGAL_bof::compute_icc_distance(A, A), 1e-6);
  EXPECT_LT(CGAL_bof::compute_icc_distance(A, A, bp::curve_matching(CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT)), 1e-6);
  EXPECT_GT(CGAL_bof::compute_icc_distance(A, B), 0.05);
  const std::vector<Curves> models = {A, B, A};
  for(auto mode : {CGAL_bof::Icc_distance_mode::TANGENT_APPROXIMATION, CGAL_bof::Icc_distance_mode::EXACT})
  {
    const Eigen::MatrixXd D = CGAL_bof::compute_icc_distance_matrix(models, bp::icc_distance_mode(mode).number_of_threads(std::size_t(2)));
    for(Eigen::Index i = 0; i < 3; ++i) EXPECT_EQ(D(i, i), 0.0);
    EXPECT_LT(D(0, 2), 1e-6) << "mode " << int(mode);
    EXPECT_GT(D(0, 1), 0.05) << "mode " << int(mode);
  }
}

TEST(IccDistance, IsSymmetric)
{
  const Curves A = random_model(5, {2, 3, 0, 1});
  const Curves B = random_model(6, {1, 3, 2});
  EXPECT_EQ(CGAL_bof::compute_icc_distance(A, B), CGAL_bof::compute_icc_distance(B, A));
  const auto optimal = bp::curve_matching(CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT);
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, optimal), CGAL_bof::compute_icc_distance(B, A, optimal), 1e-12);
  const std::vector<Curves> models = {A, B, random_model(7, {1, 1, 1, 1})};
  const Eigen::MatrixXd D = CGAL_bof::compute_icc_distance_matrix(models, bp::number_of_threads(std::size_t(2)));
  EXPECT_EQ(D, D.transpose());
}

TEST(IccDistance, MatrixIsDeterministicForASeedAndIndependentOfThreads)
{
  std::vector<Curves> models;
  for(unsigned i = 0; i < 5; ++i) models.push_back(random_model(20 + i, {1, 2, 2, 1, 1}));
  const Eigen::MatrixXd D1 = CGAL_bof::compute_icc_distance_matrix(models, bp::random_seed(3u).number_of_threads(std::size_t(1)).karcher_sample_size(std::size_t(10)));
  const Eigen::MatrixXd D2 = CGAL_bof::compute_icc_distance_matrix(models, bp::random_seed(3u).number_of_threads(std::size_t(2)).karcher_sample_size(std::size_t(10)));
  EXPECT_EQ(D1, D2);
  // A tangent embedding passed in gives the matrix computed with it.
  std::vector<const CGAL_bof::Closed_curve_3*> all;
  for(const auto& m : models)
    for(const auto& c : m) all.push_back(&c);
  const CGAL_bof::Curve_tangent_embedding e =
      CGAL_bof::compute_curve_tangent_embedding(all, bp::random_seed(3u).karcher_sample_size(std::size_t(10)));
  EXPECT_EQ(CGAL_bof::compute_icc_distance_matrix(models, bp::tangent_embedding(&e)), D1);
  models.pop_back();
  EXPECT_THROW(CGAL_bof::compute_icc_distance_matrix(models, bp::tangent_embedding(&e)), CGAL_bof::Invalid_input);
}

TEST(IccDistance, HungarianAssignmentEqualsTheBruteForceMinimumOverAllMatchings)
{
  CGAL_bof::internal::Random rng(1); // integer costs (many ties) on even trials, real ones on odd

  for(int trial = 0; trial < 60; ++trial)
  {
    const int n = 1 + trial % 5, m = 1 + (trial / 5) % 5;
    Eigen::MatrixXd C(n, m);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < m; ++j) C(i, j) = trial % 2 ? rng.uniform(0, 3) : double(rng.below(5));
    // Brute force: every injective map of the smaller side into the larger.
    const Eigen::MatrixXd S = n <= m ? C : Eigen::MatrixXd(C.transpose());
    std::vector<int> perm(static_cast<std::size_t>(S.cols()));
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do
    {
      double s = 0;
      for(Eigen::Index i = 0; i < S.rows(); ++i) s += S(i, perm[std::size_t(i)]);
      best = std::min(best, s);
    } while(std::next_permutation(perm.begin(), perm.end()));
    std::vector<int> match;
    const double h = CGAL_bof::internal::min_cost_assignment(C, &match);
    EXPECT_NEAR(h, best, 1e-12) << n << "x" << m << " trial " << trial;
    // The matching is one-to-one, covers the smaller side and achieves the value.
    std::set<int> used;
    double s = 0;
    int matched = 0;
    for(int i = 0; i < n; ++i)
      if(match[std::size_t(i)] >= 0)
      {
        EXPECT_TRUE(used.insert(match[std::size_t(i)]).second);
        s += C(i, match[std::size_t(i)]);
        ++matched;
      }
    EXPECT_EQ(matched, std::min(n, m));
    EXPECT_NEAR(s, h, 1e-12);
  }
}

TEST(IccDistance, OptimalAssignmentOfALevelIsTheBestPermutationPlusPenalties)
{
  // Level 1: three curves against two (one pays the penalty); the brute-force optimum by hand:
  // lengths A {1, 2, 6}, B {1.9, 5}: 2↔1.9 (0.1) + 6↔5 (1), 1 unmatched; d_1 = (1.1 + p)/3.
  const Curves A = {tagged_curve(1, 1.0), tagged_curve(1, 2.0), tagged_curve(1, 6.0)};
  const Curves B = {tagged_curve(1, 1.9), tagged_curve(1, 5.0)};
  const auto optimal = bp::curve_distance(Length_difference()).curve_matching(CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT);
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, optimal.empty_level_penalty(2.0)), (1.1 + 2.0) / 3, 1e-15);
  // NEAREST on the same level: A→B (0.9 + 0.1 + 1)/3, B→A (0.1 + 1)/2.
  EXPECT_NEAR(CGAL_bof::compute_icc_distance(A, B, bp::curve_distance(Length_difference())), 0.5 * (2.0 / 3 + 0.55), 1e-15);
}

TEST(IccDistance, OptimalAssignmentIsNeverBelowNearestMatchingWhenThePenaltyBoundsTheCosts)
{
  // With p ≥ every curve distance, each curve pays at least its nearest-curve distance.
  const auto nearest = bp::empty_level_penalty(3.2);
  const auto optimal = bp::empty_level_penalty(3.2).curve_matching(CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT);
  int strictly = 0;
  for(unsigned s = 0; s < 4; ++s)
  {
    const Curves A = random_model(40 + s, {3, 1, 2}), B = random_model(50 + s, {1, 3, 2});
    const double dn = CGAL_bof::compute_icc_distance(A, B, nearest), da = CGAL_bof::compute_icc_distance(A, B, optimal);
    EXPECT_GE(da, dn - 1e-12);
    strictly += da > dn + 1e-6;
  }
  EXPECT_GT(strictly, 0);
}

TEST(IccDistance, TangentApproximationIsRankCorrelatedWithTheExactDistanceOnRealCurves)
{
  const Subset25& s = subset25();
  if(s.curves.empty()) GTEST_SKIP() << "data not found: " << bof_test::data_dir() << "/shrec10_subset25";
  std::vector<Curves> some;
  for(std::size_t i = 0; i < s.curves.size(); i += 4) some.push_back(s.curves[i]); // 7 models of all 5 classes
  const Eigen::MatrixXd Dt = CGAL_bof::compute_icc_distance_matrix(some, bp::number_of_threads(std::size_t(2)));
  const Eigen::MatrixXd De = CGAL_bof::compute_icc_distance_matrix(
      some, bp::icc_distance_mode(CGAL_bof::Icc_distance_mode::EXACT).number_of_threads(std::size_t(2)));
  const std::vector<double> t = upper_triangle(Dt), e = upper_triangle(De);
  const double rho = spearman(t, e);
  double rel = 0;
  for(std::size_t k = 0; k < t.size(); ++k) rel = std::max(rel, std::abs(t[k] - e[k]) / e[k]);
  std::cout << "ICC tangent vs exact on " << some.size() << " models: Spearman " << rho << ", max relative difference " << rel
            << std::endl;
  EXPECT_GT(rho, 0.9);
  EXPECT_LT(rel, 0.5);
}

TEST(IccDistance, RegressionFloorsOnTheSubsetOfTwentyFiveModels)
{
  const Subset25& s = subset25();
  if(s.curves.empty()) GTEST_SKIP() << "data not found: " << bof_test::data_dir() << "/shrec10_subset25";
  std::vector<const CGAL_bof::Closed_curve_3*> all;
  for(const auto& m : s.curves)
    for(const auto& c : m) all.push_back(&c);
  const CGAL_bof::Curve_tangent_embedding e = CGAL_bof::compute_curve_tangent_embedding(all, bp::number_of_threads(std::size_t(2)));
  for(auto matching : {CGAL_bof::Icc_curve_matching::NEAREST, CGAL_bof::Icc_curve_matching::OPTIMAL_ASSIGNMENT})
  {
    const Eigen::MatrixXd D = CGAL_bof::compute_icc_distance_matrix(s.curves, bp::tangent_embedding(&e).curve_matching(matching));
    const auto paper = CGAL_bof::evaluate_retrieval(D, s.labels, bp::include_query(true));
    const auto psb = CGAL_bof::evaluate_retrieval(D, s.labels);
    const bool nearest = matching == CGAL_bof::Icc_curve_matching::NEAREST;
    std::cout << "icc " << (nearest ? "nearest" : "optimal assignment") << " (paper convention): NN " << paper.nn << " FT "
              << paper.ft << " ST " << paper.st << " E " << paper.e << "; (PSB) NN " << psb.nn << " FT " << psb.ft << " ST "
              << psb.st << " DCG " << psb.dcg << std::endl;
    // Floors slightly below the values measured with seed 0: nearest 0.32 / 0.496, optimal
    // assignment 0.96 / 0.928 (paper convention; the paper's ICC row: 0.76 / 0.736).
    if(nearest)
    {
      EXPECT_GE(paper.nn, 0.28);
      EXPECT_GE(paper.ft, 0.45);
    }
    else
    {
      EXPECT_GE(paper.nn, 0.88);
      EXPECT_GE(paper.ft, 0.86);
    }
  }
}
