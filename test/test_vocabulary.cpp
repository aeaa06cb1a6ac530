// Stages 6-8: keyshape vocabulary, bags of features, the collection-level distances.
#include <CGAL_bof/Bag_of_features/Fisher_vector_quantizer.h>
#include <CGAL_bof/Bag_of_features/Level_band_quantizers.h>
#include <CGAL_bof/Bag_of_features/Stacked_curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/Vlad_quantizer.h>
#include <CGAL_bof/Bag_of_features/compute_bag_of_features.h>
#include <CGAL_bof/Curve_distance/internal/synthetic_closed_curves.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Vocabulary/build_keyshape_vocabulary.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace bp = CGAL_bof::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

const double pi = 3.14159265358979323846;

// A closed curve from a parametric function, resampled to T points by arc length, normalised.
template <class F>
CGAL_bof::Closed_curve_3 make_curve(const F& f, int level = 1, double length = 1, std::size_t T = 100)
{
  const std::size_t M = 2000;
  Eigen::Matrix<double, 3, Eigen::Dynamic> P(3, M);
  for(std::size_t i = 0; i < M; ++i) P.col(Eigen::Index(i)) = f(2 * pi * double(i) / double(M));
  Eigen::Matrix<double, 3, Eigen::Dynamic> S = CGAL_bof::internal::resample_closed_polyline(P, T);
  const Eigen::Vector3d mean = S.rowwise().mean();
  S.colwise() -= mean;
  S /= CGAL_bof::internal::closed_polyline_length(S);
  CGAL_bof::Closed_curve_3 c(S);
  c.level = level;
  c.relative_length = length;
  return c;
}

// Two families: ellipses of aspect ~1.2 and "peanuts" (two lobes), with random rotations.
std::vector<CGAL_bof::Closed_curve_3> two_families(std::size_t n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<CGAL_bof::Closed_curve_3> out;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double a = 1.2 + 0.05 * u(gen), w = 0.3 + 0.05 * u(gen);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(pi * u(gen), Eigen::Vector3d(u(gen), u(gen), u(gen)).normalized()).toRotationMatrix();
    if(i % 2 == 0)
      out.push_back(make_curve([&](double t) { return Eigen::Vector3d(R * Eigen::Vector3d(a * std::cos(t), std::sin(t), 0.05 * std::sin(2 * t))); }, 1 + int(i % 5)));
    else
      out.push_back(make_curve([&](double t) {
        const double r = 1 + w * std::cos(2 * t);
        return Eigen::Vector3d(R * Eigen::Vector3d(1.6 * r * std::cos(t), (1 - 0.9 * std::pow(std::sin(t), 2)) * r * std::sin(t), 0));
      }, 1 + int(i % 5)));
  }
  return out;
}

} // namespace

TEST(Vocabulary, TangentKmeansSeparatesTwoShapeFamiliesWhateverTheirRotation)
{
  const auto curves = two_families(60, 3);
  const auto voc = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(2).karcher_sample_size(std::size_t(30)).number_of_threads(std::size_t(2)));
  ASSERT_EQ(voc.size(), 2u);
  ASSERT_EQ(voc.training_words.size(), curves.size());
  for(std::size_t i = 2; i < curves.size(); ++i)
    EXPECT_EQ(voc.training_words[i], voc.training_words[i % 2]) << "curve " << i;
  EXPECT_NE(voc.training_words[0], voc.training_words[1]);
  // A new rotated, re-started copy of a family member lands in its family's word.
  CGAL_bof::Closed_curve_3 copy = curves[3];
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.0, Eigen::Vector3d(0.3, 0.9, 0.1).normalized()).toRotationMatrix();
  Eigen::Matrix<double, 3, Eigen::Dynamic> S(3, copy.size());
  for(std::size_t j = 0; j < copy.size(); ++j) S.col(Eigen::Index(j)) = R * copy.sample((j + 37) % copy.size());
  copy.samples() = S;
  EXPECT_EQ(int(voc.nearest(copy)), voc.training_words[1]);
}

TEST(Vocabulary, LiteralKmeansIsNotRotationInvariant)
{
  // The paper's literal k-means compares coordinates: a rotated copy is far from its original.
  const auto curves = two_families(40, 5);
  const auto lit = CGAL_bof::build_keyshape_vocabulary(
      curves, bp::number_of_keyshapes(2).clustering_method(CGAL_bof::Clustering_method::LITERAL_KMEANS).pca_dimension(0));
  std::size_t agree = 0;
  for(std::size_t i = 2; i < curves.size(); ++i) agree += lit.training_words[i] == lit.training_words[i % 2];
  EXPECT_LT(agree, curves.size() - 2); // the families are not recovered
  EXPECT_EQ(lit.keyshapes.size(), 2u);
}

TEST(Vocabulary, KeyshapesAreNormalisedClosedCurves)
{
  const auto curves = two_families(40, 7);
  const auto voc = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(4).karcher_sample_size(std::size_t(20)));
  ASSERT_EQ(voc.keyshapes.size(), 4u);
  for(const auto& k : voc.keyshapes)
  {
    EXPECT_EQ(k.size(), 100u);
    EXPECT_LT(k.samples().rowwise().mean().norm(), 1e-12);
    EXPECT_NEAR(CGAL_bof::internal::closed_polyline_length(k.samples()), 1.0, 1e-9);
  }
  // Each keyshape is closer (elastic distance) to the curves of its cluster than to the others on average.
  const CGAL_bof::Elastic_closed_curve_distance d;
  for(std::size_t w = 0; w < 4; ++w)
  {
    double in = 0, out = 0;
    std::size_t nin = 0, nout = 0;
    for(std::size_t i = 0; i < curves.size(); ++i)
    {
      const double x = d(voc.keyshapes[w], curves[i]);
      if(voc.training_words[i] == int(w)) { in += x; ++nin; }
      else { out += x; ++nout; }
    }
    if(nin > 0 && nout > 0) EXPECT_LT(in / double(nin), out / double(nout)) << "keyshape " << w;
  }
}

TEST(Vocabulary, IsIdenticalForOneAndTwoThreadsAndDependsOnTheSeed)
{
  const auto curves = two_families(50, 9);
  const auto a = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(5).random_seed(3u).karcher_sample_size(std::size_t(25)).number_of_threads(std::size_t(1)));
  const auto b = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(5).random_seed(3u).karcher_sample_size(std::size_t(25)).number_of_threads(std::size_t(2)));
  const auto c = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(5).random_seed(4u).karcher_sample_size(std::size_t(25)).number_of_threads(std::size_t(2)));
  EXPECT_EQ(a.centers, b.centers);
  EXPECT_EQ(a.training_features, b.training_features);
  EXPECT_EQ(a.embedding.mean, b.embedding.mean);
  EXPECT_NE(a.embedding.mean, c.embedding.mean);
}

TEST(Vocabulary, SizeCoordinateSeparatesCurvesOfTheSameShapeAndDifferentSizes)
{
  // Circles of two sizes: without the size coordinate one shape; with it, two words.
  std::vector<CGAL_bof::Closed_curve_3> curves;
  for(int i = 0; i < 20; ++i)
    curves.push_back(make_curve([i](double t) { return Eigen::Vector3d(std::cos(t), (1 + 0.002 * i) * std::sin(t), 0.002 * i * std::sin(2 * t)); }, 1,
                                i % 2 == 0 ? 0.1 : 0.4));
  const auto with = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(2).size_weight(3.0).karcher_sample_size(std::size_t(10)));
  for(std::size_t i = 2; i < curves.size(); ++i) EXPECT_EQ(with.training_words[i], with.training_words[i % 2]);
  EXPECT_NE(with.training_words[0], with.training_words[1]);
}

TEST(BagOfFeatures, HistogramsSumToOneOrToTheNumberOfCurves)
{
  const auto curves = two_families(30, 11);
  const auto voc = CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(6).karcher_sample_size(std::size_t(15)));
  for(bool soft : {false, true})
    for(std::size_t bands : {std::size_t(1), std::size_t(5)})
    {
      const Eigen::VectorXd h = CGAL_bof::compute_bag_of_features(curves, voc, bp::soft_assignment(soft).number_of_level_bands(bands));
      EXPECT_EQ(h.size(), Eigen::Index(6 * bands));
      EXPECT_NEAR(h.sum(), 1.0, 1e-12);
      EXPECT_GE(h.minCoeff(), 0.0);
      const Eigen::VectorXd raw = CGAL_bof::compute_bag_of_features(
          curves, voc, bp::soft_assignment(soft).number_of_level_bands(bands).histogram_normalization(CGAL_bof::Histogram_normalization::NONE));
      EXPECT_NEAR(raw.sum(), double(curves.size()), 1e-9);
    }
  // Hard votes from precomputed features equal the votes of the curves.
  const Eigen::VectorXd h1 = CGAL_bof::compute_bag_of_features(curves, voc);
  std::vector<int> levels;
  for(const auto& c : curves) levels.push_back(c.level);
  const Eigen::VectorXd h2 = CGAL_bof::bag_of_features_from_features(voc.training_features, levels, voc, CGAL_bof::Bag_of_features_options());
  EXPECT_LT((h1 - h2).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(BagOfFeatures, LevelBandsSplitTheLevelsEvenly)
{
  CGAL_bof::Bag_of_features_options o;
  o.number_of_level_bands = 5;
  o.number_of_levels = 25;
  EXPECT_EQ(o.band(1), 0u);
  EXPECT_EQ(o.band(5), 0u);
  EXPECT_EQ(o.band(6), 1u);
  EXPECT_EQ(o.band(25), 4u);
  EXPECT_EQ(o.band(99), 4u);
  o.number_of_level_bands = 25;
  for(int l = 1; l <= 25; ++l) EXPECT_EQ(o.band(l), std::size_t(l - 1));
}

TEST(BagOfFeatures, TfIdfZeroesBinsPresentInEveryHistogram)
{
  std::vector<Eigen::VectorXd> h = {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 0, 2), Eigen::Vector3d(2, 0, 0)};
  const Eigen::VectorXd w = CGAL_bof::apply_tf_idf(h);
  EXPECT_DOUBLE_EQ(w[0], 0.0);
  EXPECT_NEAR(w[1], std::log(3.0), 1e-15);
  EXPECT_NEAR(w[2], std::log(3.0), 1e-15);
  EXPECT_NEAR(h[1][2], 2 * std::log(3.0), 1e-15);
}

// Histograms of different sizes were read out of bounds; an infinite bin made every weight
// meaningless (mean inf: no bin "present"). Both are errors naming the histogram, and nothing is
// reweighted.
TEST(BagOfFeatures, TfIdfOfMismatchedOrNonFiniteHistogramsIsAnErrorNamingTheHistogram)
{
  std::vector<Eigen::VectorXd> h = {Eigen::Vector3d(1, 1, 0), Eigen::Vector2d(1, 0), Eigen::Vector3d(2, 0, 0)};
  try
  {
    CGAL_bof::apply_tf_idf(h);
    ADD_FAILURE() << "no error for histograms of 3 and 2 bins";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("histogram 1 has 2 bins"), std::string::npos) << e.what();
  }
  h[1] = Eigen::Vector3d(1, std::numeric_limits<double>::infinity(), 0);
  const std::vector<Eigen::VectorXd> before = h;
  try
  {
    CGAL_bof::apply_tf_idf(h);
    ADD_FAILURE() << "no error for an infinite bin";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("histogram 1 has a NaN or infinite bin"), std::string::npos) << e.what();
  }
  for(std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(h[i], before[i]) << i;
}

TEST(Vocabulary, LiteralKmeansOfACurveWithANanSampleIsAnErrorNotAVocabulary)
{
  // The literal vectors are the samples as given: no SRV validation on the way to k-means.
  auto curves = two_families(12, 5);
  curves[7].samples()(1, 30) = std::numeric_limits<double>::quiet_NaN();
  bof_test::expect_numerical_error(
      [&] { CGAL_bof::build_keyshape_vocabulary(curves, bp::number_of_keyshapes(3).clustering_method(CGAL_bof::Clustering_method::LITERAL_KMEANS)); },
      {"vocabulary: an entry of the vector of a training curve", "NaN at (7, 91)"});
  curves[7].samples()(1, 30) = 0;
  const auto voc = CGAL_bof::build_keyshape_vocabulary(
      curves, bp::number_of_keyshapes(3).clustering_method(CGAL_bof::Clustering_method::LITERAL_KMEANS));
  Eigen::RowVectorXd y = voc.training_features.row(0);
  y[0] = std::numeric_limits<double>::infinity();
  bof_test::expect_numerical_error([&] { voc.squared_word_distances(y); }, {"squared distance of a curve to a word", "+inf"});
}

TEST(Vocabulary, TangentEmbeddingOfABadCurveInAWorkerIsAnErrorAtTheCallerForOneTwoAndEightThreads)
{
  const auto good = two_families(20, 9);
  const CGAL_bof::Curve_tangent_embedding e =
      CGAL_bof::compute_curve_tangent_embedding(good, bp::karcher_sample_size(std::size_t(10)).number_of_threads(std::size_t(2)));
  auto curves = two_families(40, 11);
  curves[29].samples()(2, 64) = std::numeric_limits<double>::quiet_NaN();
  for(std::size_t threads : {1u, 2u, 8u})
    bof_test::expect_invalid_input([&] { e.embed_all(curves, threads); }, {"sample 64 has a non-finite (NaN or infinite) coordinate"});
  curves[29].samples()(2, 64) = 0.01;
  EXPECT_EQ(e.embed_all(curves, 8).rows(), 40);
}

TEST(BagOfFeatures, NanWordDistanceIsAnErrorNotAVoteForAWord)
{
  CGAL_bof::Keyshape_vocabulary voc;
  voc.centers = CGAL_bof::internal::Row_matrix::Zero(3, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::VectorXd> d = {Eigen::Vector3d(0.5, 1, 2), Eigen::Vector3d(nan, 1, 2)};
  for(bool soft : {false, true})
  {
    CGAL_bof::Bag_of_features_options o;
    o.soft_assignment = soft;
    bof_test::expect_numerical_error([&] { CGAL_bof::bag_of_features_from_word_distances(d, {1, 2}, voc, o); },
                                     {"bag of features: the squared distance of curve 1 to a word is NaN at index 0"});
  }
}

TEST(BagOfClosedCurves, ConfigurationsParseDescribeThemselvesAndAreUnchangedByABadOverride)
{
  CGAL_bof::Bof_configuration c = CGAL_bof::Bof_configuration::paper();
  EXPECT_EQ(c.apply_overrides("bands=5:norm=none:soft=1:hks=0.5:dist=chi2"), "");
  EXPECT_EQ(c.histogram.number_of_level_bands, 5u);
  EXPECT_TRUE(c.histogram.soft_assignment);
  EXPECT_TRUE(c.chi_squared);
  EXPECT_DOUBLE_EQ(c.hks_fusion, 0.5);
  EXPECT_NE(c.apply_overrides("colour=blue"), "");
  EXPECT_NE(c.apply_overrides("k=8:bands=0"), "");
  EXPECT_EQ(c.histogram.number_of_level_bands, 5u); // a failed override changes nothing
  EXPECT_EQ(c.keyshapes, 32);
  EXPECT_EQ(c.apply_overrides("hscale=1.5:htol=0.25"), "");
  EXPECT_DOUBLE_EQ(c.hks_time_scale_range, 1.5);
  EXPECT_DOUBLE_EQ(c.hks_partial_tolerance, 0.25);
  EXPECT_NE(c.describe().find("time scales searched up to 1.5"), std::string::npos) << c.describe();
  EXPECT_NE(c.apply_overrides("hscale=0.5"), "");
  EXPECT_NE(c.apply_overrides("hscale=inf"), "");
  EXPECT_NE(c.apply_overrides("htol=1.5"), "");
  EXPECT_NE(CGAL_bof::Bof_configuration::library_default().describe(), CGAL_bof::Bof_configuration::paper().describe());
  EXPECT_EQ(c.apply_overrides("enc=words+fisher:enck=8:encbands=5:encw=0.5"), "");
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::WORDS_AND_FISHER);
  EXPECT_EQ(c.encoding_components, 8);
  EXPECT_EQ(c.encoding_level_bands, 5u);
  EXPECT_DOUBLE_EQ(c.encoding_weight, 0.5);
  EXPECT_NE(c.describe().find("words + Fisher vectors (8 components, 5 band(s), weight 0.5)"), std::string::npos) << c.describe();
  for(const char* bad : {"enc=fisher2", "enck=0", "encbands=0", "encw=0", "encw=nan"}) EXPECT_NE(c.apply_overrides(bad), "") << bad;
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::WORDS_AND_FISHER);
  for(const char* e : {"words", "vlad", "fisher", "words+vlad"}) EXPECT_EQ(c.apply_overrides(std::string("enc=") + e), "") << e;
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::WORDS_AND_VLAD);
  EXPECT_EQ(c.apply_overrides("lsigma=1.5"), "");
  EXPECT_DOUBLE_EQ(c.level_spread, 1.5);
  EXPECT_NE(c.describe().find("spread over the levels (sigma 1.5 levels)"), std::string::npos) << c.describe();
  for(const char* bad : {"lsigma=-1", "lsigma=inf", "enc=vlad", "enc=pyramid", "enc=bandwords"})
    EXPECT_NE(c.apply_overrides(bad), "") << bad; // lsigma spreads the words' votes only
  EXPECT_EQ(c.apply_overrides("lsigma=0:enc=pyramid"), "");
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::PYRAMID);
  EXPECT_NE(c.describe().find("a level pyramid of words"), std::string::npos) << c.describe();
  EXPECT_EQ(c.apply_overrides("enc=words+pairs:lsigma=1"), "");
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::WORDS_AND_PAIRS);
  EXPECT_NE(c.describe().find("words + pairs of neighbouring levels"), std::string::npos) << c.describe();
  EXPECT_NE(c.apply_overrides("enc=pairs"), ""); // lsigma is still 1
  EXPECT_EQ(c.apply_overrides("lsigma=0:enc=pairs"), "");
  EXPECT_EQ(c.encoding, CGAL_bof::Curve_encoding::PAIRS);
  EXPECT_EQ(c.apply_overrides("enc=bandwords"), "");
  EXPECT_NE(c.describe().find("words per band of levels (8 components, 5 band(s))"), std::string::npos) << c.describe();
}

// Rows of word-space coordinates: `per` points around each of `centres` (Gaussian, spread s),
// level 1 + (i mod 25).
CGAL_bof::internal::Row_matrix blobs(const std::vector<Eigen::RowVectorXd>& centres, int per, double s, unsigned seed,
                                     std::vector<int>& levels)
{
  CGAL_bof::internal::Random rng(seed);
  CGAL_bof::internal::Row_matrix X(Eigen::Index(centres.size()) * per, centres[0].size());
  levels.clear();
  for(std::size_t c = 0; c < centres.size(); ++c)
    for(int i = 0; i < per; ++i)
    {
      for(Eigen::Index j = 0; j < X.cols(); ++j) X(Eigen::Index(c) * per + i, j) = centres[c][j] + s * rng.normal();
      levels.push_back(1 + int(levels.size() % 25));
    }
  return X;
}

Eigen::RowVectorXd row(std::initializer_list<double> v)
{
  Eigen::RowVectorXd r(Eigen::Index(v.size()));
  Eigen::Index i = 0;
  for(double x : v) r[i++] = x;
  return r;
}

TEST(CurveEncodings, VladSumsEachCurvesResidualToItsNearestWordThenNormalises)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0, 0}), row({10, 0, 0})}, 200, 0.5, 3, levels);
  CGAL_bof::Quantizer_training how;
  how.seed = 1;
  CGAL_bof::Vlad_quantizer q(2, 1, 1.0); // power 1: the plain normalised residual sums
  q.train(X, levels, how);
  ASSERT_EQ(q.dimension(), 6u);
  const auto& w = q.words();
  const int near_origin = w(0, 0) < w(1, 0) ? 0 : 1;
  EXPECT_NEAR(w(near_origin, 0), 0, 0.15);
  EXPECT_NEAR(w(1 - near_origin, 0), 10, 0.15);
  // three curves: two near the origin's word, one near the other
  CGAL_bof::internal::Row_matrix c(3, 3);
  c << 1, 0, 0, 0, 2, 0, 9, 0, 1;
  const std::vector<int> l = {1, 2, 3};
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  expected.segment(3 * near_origin, 3) = (c.row(0) + c.row(1) - 2 * w.row(near_origin)).transpose();
  expected.segment(3 * (1 - near_origin), 3) = (c.row(2) - w.row(1 - near_origin)).transpose();
  expected.normalize();
  const Eigen::VectorXd v = q.histogram(c, l);
  EXPECT_LT((v - expected).norm(), 1e-12);
  // the order of the curves does not matter; the power keeps signs and the unit norm
  CGAL_bof::internal::Row_matrix p(3, 3);
  p << c.row(2), c.row(0), c.row(1);
  EXPECT_LT((q.histogram(p, {3, 1, 2}) - v).norm(), 1e-12);
  CGAL_bof::Vlad_quantizer sq(2, 5);
  sq.train(X, levels, how);
  const Eigen::VectorXd vs = sq.histogram(c, l);
  EXPECT_EQ(vs.size(), 5 * 6);
  EXPECT_NEAR(vs.norm(), 1, 1e-12);
  EXPECT_EQ(vs.segment(6, 24).norm(), 0) << "levels 1-3 are all in the first of 5 bands";
  bof_test::expect_invalid_input([&] { q.histogram(c, {1, 2}); }, {"VLAD", "one level per curve"});
  bof_test::expect_invalid_input([&] { q.histogram(c.leftCols(2), l); }, {"VLAD", "2 coordinates", "trained on 3"});
  bof_test::expect_invalid_input([] { CGAL_bof::Vlad_quantizer(0); }, {"VLAD"});
}

TEST(CurveEncodings, FisherVectorOfOneGaussianIsTheWhitenedGradientOfItsLogLikelihood)
{
  // One component: EM gives the sample mean and variance, and the Fisher vector is
  // G_mu = 1/N sum u_i, G_sigma = 1/(N sqrt 2) sum (u_i^2 - 1), u = (x - mu)/sigma per coordinate.
  std::vector<int> levels;
  const auto X = blobs({row({1, -2})}, 500, 0.7, 5, levels);
  CGAL_bof::Quantizer_training how;
  CGAL_bof::Fisher_vector_quantizer q(1, 1, 1.0);
  q.train(X, levels, how);
  const Eigen::RowVectorXd mu = X.colwise().mean();
  const Eigen::RowVectorXd var = (X.rowwise() - mu).colwise().squaredNorm() / double(X.rows());
  EXPECT_LT((q.means().row(0) - mu).norm(), 1e-12);
  EXPECT_LT((q.variances().row(0) - var).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(q.weights()[0], 1);
  CGAL_bof::internal::Row_matrix c(2, 2);
  c << 2, -2, 1, 0;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(4);
  for(Eigen::Index i = 0; i < 2; ++i)
    for(Eigen::Index j = 0; j < 2; ++j)
    {
      const double u = (c(i, j) - mu[j]) / std::sqrt(var[j]);
      g[j] += u / 2;
      g[2 + j] += (u * u - 1) / (2 * std::sqrt(2.0));
    }
  g.normalize();
  EXPECT_LT((q.histogram(c, {1, 7}) - g).norm(), 1e-12);
}

TEST(CurveEncodings, FisherMixtureFindsSeparatedBlobsAndDoesNotDependOnTheThreads)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0, 0}), row({8, 0, 0}), row({0, 8, 4})}, 3000, 1.0, 9, levels);
  CGAL_bof::Quantizer_training how;
  how.seed = 4;
  how.number_of_threads = 1;
  CGAL_bof::Fisher_vector_quantizer a(3);
  a.train(X, levels, how);
  how.number_of_threads = 2;
  CGAL_bof::Fisher_vector_quantizer b(3);
  b.train(X, levels, how);
  EXPECT_EQ(a.means(), b.means());
  EXPECT_EQ(a.variances(), b.variances());
  EXPECT_EQ(a.weights(), b.weights());
  for(Eigen::Index k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(a.weights()[k], 1.0 / 3, 0.01);
    for(Eigen::Index j = 0; j < 3; ++j) EXPECT_NEAR(a.variances()(k, j), 1.0, 0.1) << k << ", " << j;
  }
  // the mean log-likelihood of the fit: that of the true mixture of three far unit Gaussians of
  // equal weights, E[log N(x; mu, I)] + log 1/3 = -3/2 log(2 pi e) - log 3 per point
  EXPECT_NEAR(a.log_likelihood(), -1.5 * std::log(2 * pi * std::exp(1.0)) - std::log(3.0), 0.05);
  // write / read gives the same vectors; a truncated state is refused
  std::ostringstream out(std::ios::binary);
  a.write(out);
  CGAL_bof::Fisher_vector_quantizer c;
  std::istringstream in(out.str(), std::ios::binary);
  c.read(in);
  const std::vector<int> l(50, 3);
  EXPECT_EQ(c.histogram(X.topRows(50), l), a.histogram(X.topRows(50), l));
  EXPECT_EQ(a.histogram(X.topRows(50), l).size(), 2 * 3 * 3);
  std::istringstream cut(out.str().substr(0, out.str().size() - 9), std::ios::binary);
  bof_test::expect_invalid_input([&] { c.read(cut); }, {"Fisher", "truncated"});
}

TEST(CurveEncodings, StackedPartsAreScaledToAMedianTrainingDistanceOfTheirWeight)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0}), row({6, 0}), row({0, 6})}, 120, 1.0, 2, levels);
  CGAL_bof::Quantizer_training how;
  how.number_of_words = 3;
  how.histogram.soft_assignment = true;
  for(Eigen::Index i = 0; i < X.rows(); ++i) how.models.push_back(std::size_t(i / 12)); // 30 models of 12 curves
  CGAL_bof::Stacked_curve_quantizer s;
  s.add(CGAL_bof::Curve_quantizer(CGAL_bof::Keyshape_quantizer())).add(CGAL_bof::Curve_quantizer(CGAL_bof::Vlad_quantizer(3)), 0.5);
  s.train(X, levels, how);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.dimension(), 3u + 6u);
  std::vector<Eigen::VectorXd> parts[2];
  for(std::size_t m = 0; m < 30; ++m)
  {
    const std::vector<int> l(levels.begin() + std::ptrdiff_t(12 * m), levels.begin() + std::ptrdiff_t(12 * m + 12));
    const Eigen::VectorXd h = s.histogram(X.middleRows(Eigen::Index(12 * m), 12), l);
    EXPECT_EQ(h.head(3), s.scale(0) * s.part(0).histogram(X.middleRows(Eigen::Index(12 * m), 12), l));
    parts[0].push_back(h.head(3));
    parts[1].push_back(h.tail(6));
  }
  EXPECT_NEAR(CGAL_bof::internal::median_pairwise_l1_distance(parts[0]), 1.0, 1e-12);
  EXPECT_NEAR(CGAL_bof::internal::median_pairwise_l1_distance(parts[1]), 0.5, 1e-12);
  std::ostringstream out(std::ios::binary);
  s.write(out);
  CGAL_bof::Stacked_curve_quantizer back;
  back.add(CGAL_bof::Curve_quantizer(CGAL_bof::Keyshape_quantizer())).add(CGAL_bof::Curve_quantizer(CGAL_bof::Vlad_quantizer(3)));
  std::istringstream in(out.str(), std::ios::binary);
  back.read(in);
  EXPECT_EQ(back.histogram(X.topRows(12), std::vector<int>(12, 1)), s.histogram(X.topRows(12), std::vector<int>(12, 1)));
  CGAL_bof::Stacked_curve_quantizer one;
  one.add(CGAL_bof::Curve_quantizer(CGAL_bof::Keyshape_quantizer()));
  std::istringstream again(out.str(), std::ios::binary);
  bof_test::expect_invalid_input([&] { one.read(again); }, {"stacked", "2 parts"});
  // a model index per row missing: refused before training, the quantiser left as it was
  const double scale1 = s.scale(1);
  CGAL_bof::Quantizer_training bad = how;
  bad.models.pop_back();
  bof_test::expect_invalid_input([&] { s.train(X, levels, bad); }, {"stacked", "one model index per training row"});
  EXPECT_EQ(s.scale(1), scale1);
  // without the models the scale is the weight
  how.models.clear();
  s.train(X, levels, how);
  EXPECT_EQ(s.scale(1), 0.5);
}

// The histogram of `how`'s words over the rows of one model (m of 30, 12 rows each).
static std::pair<CGAL_bof::internal::Row_matrix, std::vector<int>> model_rows(const CGAL_bof::internal::Row_matrix& X,
                                                                              const std::vector<int>& levels, std::size_t m)
{
  return {X.middleRows(Eigen::Index(12 * m), 12),
          std::vector<int>(levels.begin() + std::ptrdiff_t(12 * m), levels.begin() + std::ptrdiff_t(12 * m + 12))};
}

TEST(CurveEncodings, TheLevelPyramidHoldsOneVocabularyAtEveryResolutionEachOfMedianDistanceOne)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0}), row({6, 0}), row({0, 6})}, 120, 1.0, 2, levels);
  CGAL_bof::Quantizer_training how;
  how.number_of_words = 3;
  how.histogram.soft_assignment = true;
  how.histogram.number_of_level_bands = 25;
  for(Eigen::Index i = 0; i < X.rows(); ++i) how.models.push_back(std::size_t(i / 12));
  CGAL_bof::Level_pyramid_quantizer p;
  p.train(X, levels, how);
  ASSERT_EQ(p.dimension(), 3u * (1 + 5 + 25));
  CGAL_bof::Keyshape_quantizer fine; // the same k-means, the finest resolution
  fine.train(X, levels, how);
  std::vector<Eigen::VectorXd> parts[3];
  double scale[3] = {0, 0, 0};
  for(std::size_t m = 0; m < 30; ++m)
  {
    const auto [x, l] = model_rows(X, levels, m);
    const Eigen::VectorXd h = p.histogram(x, l), f = fine.histogram(x, l);
    parts[0].push_back(h.head(3));
    parts[1].push_back(h.segment(3, 15));
    parts[2].push_back(h.tail(75));
    for(int r = 0; r < 3; ++r)
      if(m == 0) scale[r] = parts[r].back().sum() / f.sum(); // each resolution holds every vote once, times its scale
    // the finest resolution is the plain words' histogram; a coarser band is the sum of the
    // finer ones it covers
    EXPECT_LT((h.tail(75) - scale[2] * f).norm(), 1e-12 * f.norm());
    for(Eigen::Index b = 0; b < 5; ++b)
    {
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(3);
      for(Eigen::Index c = 5 * b; c < 5 * b + 5; ++c) sum += f.segment(3 * c, 3);
      EXPECT_LT((h.segment(3 + 3 * b, 3) - scale[1] * sum).norm(), 1e-12 * f.norm()) << m << ", " << b;
    }
    EXPECT_LT((h.head(3) - scale[0] * f.reshaped(3, 25).rowwise().sum()).norm(), 1e-12 * f.norm());
  }
  for(int r = 0; r < 3; ++r) EXPECT_NEAR(CGAL_bof::internal::median_pairwise_l1_distance(parts[r]), 1.0, 1e-12) << r;
  std::ostringstream out(std::ios::binary);
  p.write(out);
  CGAL_bof::Level_pyramid_quantizer back;
  std::istringstream in(out.str(), std::ios::binary);
  back.read(in);
  const auto [x0, l0] = model_rows(X, levels, 0);
  EXPECT_EQ(back.histogram(x0, l0), p.histogram(x0, l0));
  CGAL_bof::Level_pyramid_quantizer other({1, 5, 24});
  std::istringstream again(out.str(), std::ios::binary);
  bof_test::expect_invalid_input([&] { other.read(again); }, {"pyramid", "25 bands", "24"});
  bof_test::expect_invalid_input([] { CGAL_bof::Level_pyramid_quantizer({1, 0}); }, {"pyramid", "0 level bands"});
}

TEST(CurveEncodings, EachBandOfLevelsHasTheVocabularyOfItsOwnCurves)
{
  // three bands of 25 levels: 1-9, 10-17, 18-25 (as the histograms cut them); the curves of band
  // v lie around (10 v, 0) and (10 v, 4)
  std::vector<int> levels;
  const auto X0 = blobs({row({0, 0}), row({0, 4})}, 180, 0.5, 7, levels);
  CGAL_bof::internal::Row_matrix X = X0;
  for(Eigen::Index i = 0; i < X.rows(); ++i)
  {
    const int l = levels[std::size_t(i)];
    X(i, 0) += 10.0 * (l <= 9 ? 0 : l <= 17 ? 1 : 2);
  }
  CGAL_bof::Quantizer_training how;
  how.number_of_words = 2;
  how.histogram.soft_assignment = true;
  how.histogram.number_of_level_bands = 25;
  const CGAL_bof::Curve_quantizer words(CGAL_bof::Keyshape_quantizer{});
  CGAL_bof::Per_level_band_quantizer q(words, 3);
  q.train(X, levels, how);
  // each band: 2 words and 25 / 3 = 8 level bands of its own
  ASSERT_EQ(q.dimension(), 3u * 2 * 8);
  const int first[] = {1, 10, 18}, last[] = {9, 17, 25};
  for(int v = 0; v < 3; ++v)
  {
    // the part of band v is the words trained on band v's rows alone, levels renumbered
    std::vector<Eigen::Index> rows;
    std::vector<int> local;
    for(std::size_t i = 0; i < levels.size(); ++i)
      if(levels[i] >= first[v] && levels[i] <= last[v])
      {
        rows.push_back(Eigen::Index(i));
        local.push_back(levels[i] - first[v] + 1);
      }
    CGAL_bof::internal::Row_matrix xv(Eigen::Index(rows.size()), 2);
    for(std::size_t r = 0; r < rows.size(); ++r) xv.row(Eigen::Index(r)) = X.row(rows[r]);
    CGAL_bof::Quantizer_training sub = how;
    sub.histogram.number_of_levels = std::size_t(last[v] - first[v] + 1);
    sub.histogram.number_of_level_bands = 8;
    CGAL_bof::Keyshape_quantizer alone;
    alone.train(xv, local, sub);
    for(Eigen::Index k = 0; k < 2; ++k) EXPECT_NEAR(alone.words().centers(k, 0), 10.0 * v, 0.2) << v; // its own words
    // a model with curves of band v only: that part, zeros elsewhere
    const CGAL_bof::internal::Row_matrix x = xv.topRows(10);
    std::vector<int> global(10);
    for(int r = 0; r < 10; ++r) global[std::size_t(r)] = levels[std::size_t(rows[std::size_t(r)])];
    const Eigen::VectorXd h = q.histogram(x, global);
    EXPECT_LT((h.segment(16 * v, 16) - alone.histogram(x, std::vector<int>(local.begin(), local.begin() + 10))).norm(), 1e-12) << v;
    EXPECT_DOUBLE_EQ(h.sum(), h.segment(16 * v, 16).sum()) << v;
  }
  std::ostringstream out(std::ios::binary);
  q.write(out);
  CGAL_bof::Per_level_band_quantizer back(words, 3);
  std::istringstream in(out.str(), std::ios::binary);
  back.read(in);
  EXPECT_EQ(back.histogram(X.topRows(40), std::vector<int>(levels.begin(), levels.begin() + 40)),
            q.histogram(X.topRows(40), std::vector<int>(levels.begin(), levels.begin() + 40)));
  CGAL_bof::Per_level_band_quantizer five(words, 5);
  std::istringstream again(out.str(), std::ios::binary);
  bof_test::expect_invalid_input([&] { five.read(again); }, {"per-band", "3 bands"});
  // a band without enough training curves is named
  std::vector<int> low;
  const auto Y = blobs({row({0, 0})}, 40, 0.5, 3, low);
  for(int& l : low) l = 1 + (l - 1) % 9; // levels 1-9 only: bands 1 and 2 are empty
  bof_test::expect_invalid_input([&] { q.train(Y, low, how); }, {"per-band", "band 1 (levels 10-17, 0 training curves)"});
  // a failed training (here: more bands than levels) leaves the trained quantiser as it was
  const Eigen::VectorXd before = q.histogram(X.topRows(40), std::vector<int>(levels.begin(), levels.begin() + 40));
  CGAL_bof::Quantizer_training two_levels = how;
  two_levels.histogram.number_of_levels = 2;
  bof_test::expect_invalid_input([&] { q.train(X, levels, two_levels); }, {"per-band", "3 bands of levels for 2 levels"});
  EXPECT_EQ(q.histogram(X.topRows(40), std::vector<int>(levels.begin(), levels.begin() + 40)), before);
}

TEST(CurveEncodings, TheLevelSpreadKeepsOneVotePerCurveAndIsTheBandsForASmallSigma)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0}), row({6, 0})}, 100, 1.0, 5, levels);
  CGAL_bof::Quantizer_training how;
  how.number_of_words = 2;
  how.histogram.number_of_level_bands = 25; // hard votes, raw counts
  how.histogram.normalization = CGAL_bof::Histogram_normalization::NONE;
  const CGAL_bof::Curve_quantizer words(CGAL_bof::Keyshape_quantizer{});
  CGAL_bof::Level_spread_quantizer s(words, 1.0), sharp(words, 1e-3);
  s.train(X, levels, how);
  sharp.train(X, levels, how);
  CGAL_bof::Keyshape_quantizer plain;
  plain.train(X, levels, how);
  ASSERT_EQ(s.dimension(), 50u);
  // one curve of level 13, hard vote for word k in band 12: spread over the bands as
  // exp(-(b - 12)^2 / 2) / Z
  const CGAL_bof::internal::Row_matrix one = X.topRows(1);
  const Eigen::VectorXd h = plain.histogram(one, {13}), g = s.histogram(one, {13});
  Eigen::Index k = 0;
  h.segment(24, 2).maxCoeff(&k);
  double z = 0;
  for(int b = 0; b < 25; ++b) z += std::exp(-0.5 * (b - 12) * (b - 12));
  for(int b = 0; b < 25; ++b)
  {
    EXPECT_NEAR(g[2 * b + k], std::exp(-0.5 * (b - 12) * (b - 12)) / z, 1e-14) << b;
    EXPECT_EQ(g[2 * b + 1 - k], 0) << b;
  }
  // every curve one vote in all (also at the ends, where the Gaussian is cut); sigma -> 0 is the bands
  const CGAL_bof::internal::Row_matrix many = X.topRows(60);
  const std::vector<int> l(levels.begin(), levels.begin() + 60);
  EXPECT_NEAR(s.histogram(many, l).sum(), 60.0, 1e-12);
  EXPECT_NEAR(s.histogram(X.topRows(1), {25}).sum(), 1.0, 1e-14);
  EXPECT_EQ(sharp.histogram(many, l), plain.histogram(many, l));
  std::ostringstream out(std::ios::binary);
  s.write(out);
  CGAL_bof::Level_spread_quantizer back(words, 1.0), wider(words, 7.0);
  std::istringstream in(out.str(), std::ios::binary);
  back.read(in);
  EXPECT_EQ(back.histogram(many, l), s.histogram(many, l));
  EXPECT_EQ(back.weights(), s.weights());
  std::istringstream again(out.str(), std::ios::binary);
  bof_test::expect_invalid_input([&] { wider.read(again); }, {"level spread", "sigma"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Level_spread_quantizer(words, 0.0); }, {"level spread", "sigma"});
  CGAL_bof::Level_spread_quantizer odd(CGAL_bof::Curve_quantizer(CGAL_bof::Vlad_quantizer(2)), 1.0); // 2 x 2 values for 25 bands
  bof_test::expect_invalid_input([&] { odd.train(X, levels, how); }, {"level spread", "not a multiple"});
}

TEST(CurveEncodings, LevelPairsCountTheWordsOfNeighbouringLevelsFromTheCentreOutwards)
{
  std::vector<int> levels;
  const auto X = blobs({row({0, 0}), row({10, 0})}, 100, 0.3, 8, levels);
  CGAL_bof::Quantizer_training how;
  how.number_of_words = 7; // the quantiser's own K = 2 wins
  how.histogram.normalization = CGAL_bof::Histogram_normalization::NONE; // raw counts, as bof's
  CGAL_bof::Level_pair_quantizer one(2), two(2, 2);
  one.train(X, levels, how);
  two.train(X, levels, how);
  ASSERT_EQ(one.dimension(), 4u);
  ASSERT_EQ(two.dimension(), 8u);
  const auto& c = one.words().words().centers;
  const Eigen::Index a = c(0, 0) < 5 ? 0 : 1, b = 1 - a; // word a near (0, 0), word b near (10, 0)
  // A model: two curves of word a at level 1, one of b at level 2, one of a at level 3, and one
  // of b at level 15 after one of a at level 14 (levels 14-25 are the second of two bands).
  CGAL_bof::internal::Row_matrix m(6, 2);
  m << 0.1, 0, -0.1, 0.1, 10, 0.2, 0.2, 0, 0, -0.2, 9.9, 0;
  const std::vector<int> l = {1, 1, 2, 3, 14, 15};
  const Eigen::VectorXd h = one.histogram(m, l);
  // hard votes: (inner word, outer word) pairs a→b: 2 (levels 1→2) + 1 (14→15), b→a: 1 (2→3)
  EXPECT_EQ(h[a * 2 + b], 3);
  EXPECT_EQ(h[b * 2 + a], 1);
  EXPECT_EQ(h[a * 2 + a], 0);
  EXPECT_EQ(h[b * 2 + b], 0);
  // per band of the inner level: 1→2 and 2→3 in band 0, 14→15 in band 1
  const Eigen::VectorXd g = two.histogram(m, l);
  EXPECT_EQ(g[a * 2 + b], 2);
  EXPECT_EQ(g[b * 2 + a], 1);
  EXPECT_EQ(g[4 + a * 2 + b], 1);
  EXPECT_EQ(g.sum(), h.sum());
  // order of the curves does not matter
  CGAL_bof::internal::Row_matrix r = m.colwise().reverse();
  EXPECT_EQ(one.histogram(r, std::vector<int>(l.rbegin(), l.rend())), h);
  // soft votes: every vote sums to one, so the entries sum to Σ_ℓ n_ℓ n_{ℓ+1} = 2·1 + 1·1 + 1·1
  how.histogram.soft_assignment = true;
  CGAL_bof::Level_pair_quantizer soft(2);
  soft.train(X, levels, how);
  EXPECT_NEAR(soft.histogram(m, l).sum(), 4.0, 1e-12);
  // L1-normalised (bof-paper's histograms): divided by the number of pairs
  how.histogram.normalization = CGAL_bof::Histogram_normalization::L1;
  CGAL_bof::Level_pair_quantizer l1(2);
  l1.train(X, levels, how);
  EXPECT_NEAR(l1.histogram(m, l).sum(), 1.0, 1e-12);
  EXPECT_LT((4.0 * l1.histogram(m, l) - soft.histogram(m, l)).norm(), 1e-12);
  std::ostringstream out(std::ios::binary);
  two.write(out);
  CGAL_bof::Level_pair_quantizer back(2, 2), other(2, 3);
  std::istringstream in(out.str(), std::ios::binary);
  back.read(in);
  EXPECT_EQ(back.histogram(m, l), g);
  std::istringstream again(out.str(), std::ios::binary);
  bof_test::expect_invalid_input([&] { other.read(again); }, {"level pair", "2 bands"});
  bof_test::expect_invalid_input([] { CGAL_bof::Level_pair_quantizer(2, 0); }, {"level pair", "0 level bands"});
}

TEST(BagOfClosedCurves, RegressionFloorsOnTheSubsetOfTwentyFiveModels)
{
  const std::string dir = bof_test::data_dir() + "/shrec10_subset25";
  if(!bof_test::file_exists(dir + "/shrec10_subset25.cla")) GTEST_SKIP() << "data not found: " << dir;
  const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(dir);
  std::vector<std::vector<CGAL_bof::Closed_curve_3>> curves(ds.number_of_models());
  std::vector<CGAL_bof::Laplace_beltrami_eigenbasis> bases(ds.number_of_models());
  CGAL_bof::internal::parallel_for(ds.number_of_models(), 2, [&](std::size_t i) {
    Mesh tm;
    CGAL_bof::extract_shape_curves_from_file(ds.models[i].mesh_file, tm, std::back_inserter(curves[i]), bp::eigenbasis_output(&bases[i]));
  });
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bp_;
  for(const auto& b : bases) bp_.push_back(&b);
  const std::vector<std::string> labels = [&] {
    std::vector<std::string> l;
    for(const auto& m : ds.models) l.push_back(ds.class_names[m.class_index]);
    return l;
  }();
  CGAL_bof::Bof_shared_work shared;
  const Eigen::MatrixXd Db = CGAL_bof::compute_bof_distance_matrix(curves, bp_, CGAL_bof::Bof_configuration::library_default(),
                                                                   bp::number_of_threads(std::size_t(2)), &shared);
  const auto sb = CGAL_bof::evaluate_retrieval(Db, labels, bp::include_query(true));
  std::cout << "bof (paper convention): NN " << sb.nn << " FT " << sb.ft << " ST " << sb.st << std::endl;
  // Issue 5 floors (the paper's BOF row) and issue 10 (perfect), for the library's default.
  EXPECT_GE(sb.nn, 0.88);
  EXPECT_GE(sb.ft, 0.824);
  EXPECT_GE(sb.st, 0.968);
  EXPECT_GE(sb.ft, 0.96);
  const Eigen::MatrixXd Dp = CGAL_bof::compute_bof_distance_matrix(curves, bp_, CGAL_bof::Bof_configuration::paper(),
                                                                   bp::number_of_threads(std::size_t(2)), &shared);
  const auto sp = CGAL_bof::evaluate_retrieval(Dp, labels, bp::include_query(true));
  std::cout << "bof-paper (paper convention): NN " << sp.nn << " FT " << sp.ft << " ST " << sp.st << std::endl;
  // A regression floor for the reproduction (measured 0.84 / 0.728 / 0.856 with seed 0).
  EXPECT_GE(sp.nn, 0.75);
  EXPECT_GE(sp.ft, 0.6);
}

// The plain Lloyd iteration after the k-means++ seeding of internal::kmeans_single() (its
// previous body, every distance computed at every iteration): the reference of its bounds.
static CGAL_bof::internal::Kmeans_result plain_lloyd(const CGAL_bof::internal::Row_matrix& X,
                                                     CGAL_bof::internal::Row_matrix centers, int max_iterations)
{
  namespace bi = CGAL_bof::internal;
  const Eigen::Index n = X.rows(), d = X.cols(), k = centers.rows();
  bi::Kmeans_result r;
  r.centers = std::move(centers);
  r.labels.assign(std::size_t(n), -1);
  std::vector<double> sq(std::size_t(n), 0);
  for(int it = 0; it < max_iterations; ++it)
  {
    bool changed = false;
    for(Eigen::Index i = 0; i < n; ++i)
    {
      const int c = bi::nearest_center(r.centers, X.data() + i * d, d, &sq[std::size_t(i)]);
      if(c != r.labels[std::size_t(i)]) { changed = true; r.labels[std::size_t(i)] = c; }
    }
    r.iterations = it + 1;
    if(!changed && it > 0) break;
    bi::Row_matrix sums = bi::Row_matrix::Zero(k, d);
    std::vector<int> counts(std::size_t(k), 0);
    for(Eigen::Index i = 0; i < n; ++i)
    {
      sums.row(r.labels[std::size_t(i)]) += X.row(i);
      ++counts[std::size_t(r.labels[std::size_t(i)])];
    }
    for(Eigen::Index c = 0; c < k; ++c)
      if(counts[std::size_t(c)] > 0)
        r.centers.row(c) = sums.row(c) / double(counts[std::size_t(c)]);
      else
      {
        const auto worst = std::max_element(sq.begin(), sq.end()) - sq.begin();
        r.centers.row(c) = X.row(worst);
        sq[std::size_t(worst)] = 0;
      }
  }
  for(Eigen::Index i = 0; i < n; ++i) r.labels[std::size_t(i)] = bi::nearest_center(r.centers, X.data() + i * d, d, &sq[std::size_t(i)]);
  for(double v : sq) r.inertia += v;
  return r;
}

TEST(Kmeans, KmeansBoundsGiveTheLloydResult)
{
  // Overlapping Gaussian-like blobs (many points near the boundaries, where the bounds cannot
  // skip), more words than blobs, and a copy of some points (coincident centres, empty clusters).
  namespace bi = CGAL_bof::internal;
  for(int trial = 0; trial < 3; ++trial)
  {
    bi::Random rng(40 + std::uint64_t(trial));
    const int n = 6000, d = trial == 2 ? 31 : 8, k = trial == 0 ? 12 : 40;
    bi::Row_matrix X(n, d);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < d; ++j)
        X(i, j) = (i < 200 ? 0.0 : double((i * 7 + j) % 5)) + (i < 200 ? 0.0 : rng.uniform() + rng.uniform() - 1.0);
    for(std::uint64_t seed : {1u, 2u})
    {
      const bi::Kmeans_result fast = bi::kmeans_single(X, k, 100, seed, 2);
      bi::Kmeans_result seeding = bi::kmeans_single(X, k, 0, seed, 1); // the k-means++ centres only
      const bi::Kmeans_result reference = plain_lloyd(X, seeding.centers, 100);
      EXPECT_EQ(fast.labels, reference.labels) << "trial " << trial << ", seed " << seed;
      EXPECT_EQ(fast.centers, reference.centers) << "trial " << trial << ", seed " << seed;
      EXPECT_EQ(fast.inertia, reference.inertia) << "trial " << trial << ", seed " << seed;
      EXPECT_EQ(fast.iterations, reference.iterations) << "trial " << trial << ", seed " << seed;
      EXPECT_GT(fast.iterations, 3) << "a test of the bounds needs iterations after the first";
    }
  }
}

TEST(Kmeans, SameClustersWhateverTheNumberOfThreadsAndTheBlobsAreFound)
{
  // 5 blobs of 2500 points in 6 dimensions (several 2048-point blocks): the partition of the
  // points, the centres and the inertia must be bit-identical on 1, 2 and 3 threads, with the
  // restarts run in parallel (restarts % threads == 0) or one after the other (otherwise).
  const int blobs = 5, per_blob = 2500, d = 6;
  CGAL_bof::internal::Row_matrix X(blobs * per_blob, d);
  CGAL_bof::internal::Random rng(7);
  for(int b = 0; b < blobs; ++b)
    for(int i = 0; i < per_blob; ++i)
      for(int j = 0; j < d; ++j) X(b * per_blob + i, j) = 10.0 * ((b >> (j % 3)) & 1) + (j == 5 ? 10.0 * b : 0.0) + rng.uniform();
  for(int restarts : {3, 4})
  {
    const auto r1 = CGAL_bof::internal::kmeans(X, blobs, restarts, 100, 11u, 1);
    for(std::size_t threads : {std::size_t(2), std::size_t(3)})
    {
      const auto rt = CGAL_bof::internal::kmeans(X, blobs, restarts, 100, 11u, threads);
      EXPECT_EQ(rt.labels, r1.labels) << restarts << " restarts, " << threads << " threads";
      EXPECT_EQ(rt.centers, r1.centers) << restarts << " restarts, " << threads << " threads";
      EXPECT_EQ(rt.inertia, r1.inertia) << restarts << " restarts, " << threads << " threads";
      EXPECT_EQ(rt.restart, r1.restart);
    }
    // Each blob is one cluster.
    for(int b = 0; b < blobs; ++b)
      for(int i = 1; i < per_blob; ++i) ASSERT_EQ(r1.labels[b * per_blob + i], r1.labels[b * per_blob]) << "blob " << b;
    std::vector<int> first;
    for(int b = 0; b < blobs; ++b) first.push_back(r1.labels[b * per_blob]);
    std::sort(first.begin(), first.end());
    EXPECT_EQ(std::unique(first.begin(), first.end()) - first.begin(), blobs);
  }
}
