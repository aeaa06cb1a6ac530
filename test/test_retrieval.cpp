// Stages 7-9 helpers: histogram distances, distance matrices, PSB matrix files, the evaluation of
// retrieval (psbTable / psbPlot semantics and the paper's convention), precision-recall writers.
#include <CGAL_bof/Bag_of_features/histogram_distances.h>
#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/IO/write_pr_curves_svg.h>
#include <CGAL_bof/Retrieval/distance_matrix.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/Retrieval/psb_matrix.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <gtest/gtest.h>

#include "test_errors.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include <chrono>
#include <mutex>
#include <new>
#include <thread>

#if defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

namespace bp = CGAL_bof::parameters;

namespace {

// Same rules as test/include/test_meshes.h (not included: it pulls CGAL's mesh processing headers,
// which this test does not need).
std::string data_dir()
{
  if(const char* d = std::getenv("BOF_DATA_DIR")) return d;
#ifdef BOF_DATA_DIR_DEFAULT
  return BOF_DATA_DIR_DEFAULT;
#else
  return "../shared/data";
#endif
}

std::string reference_dir()
{
  if(const char* d = std::getenv("BOF_REFERENCE_DIR")) return d;
#ifdef BOF_REFERENCE_DIR_DEFAULT
  return BOF_REFERENCE_DIR_DEFAULT;
#else
  return "../shared/reference";
#endif
}

std::string scratch(const std::string& name)
{
#ifdef BOF_BINARY_DIR
  const std::filesystem::path d = std::filesystem::path(BOF_BINARY_DIR) / "test_scratch" / "retrieval";
#else
  const std::filesystem::path d = std::filesystem::path("test_scratch") / "retrieval";
#endif
  std::filesystem::create_directories(d);
  return (d / name).string();
}

bool file_exists(const std::string& f) { return std::filesystem::is_regular_file(f); }

std::vector<std::string> labels_of(std::size_t classes, std::size_t per_class)
{
  std::vector<std::string> l;
  for(std::size_t c = 0; c < classes; ++c)
    for(std::size_t i = 0; i < per_class; ++i) l.push_back("class" + std::to_string(c));
  return l;
}

// A random symmetric matrix with a zero diagonal and positive, almost surely distinct entries.
Eigen::MatrixXd random_matrix(std::size_t n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.01, 1.0);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = i + 1; j < n; ++j) D(i, j) = D(j, i) = u(gen);
  return D;
}

// A matrix that is small within classes of `per_class` consecutive models plus noise, so that
// rankings are good but not perfect.
Eigen::MatrixXd noisy_class_matrix(std::size_t classes, std::size_t per_class, double noise, unsigned seed)
{
  const std::size_t n = classes * per_class;
  Eigen::MatrixXd D = random_matrix(n, seed) * noise;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
      if(i != j && i / per_class != j / per_class) D(i, j) += 0.5;
  return D;
}

// The hand-made 6-model example: classes A = {0, 1, 2}, B = {3, 4, 5}. Row 0 has a tie
// D(0,1) = D(0,3) = 1 (index order puts the relevant model 1 first); row 4 has a tie
// D(4,2) = D(4,3) = 2 (index order puts the irrelevant model 2 first).
Eigen::MatrixXd hand_matrix()
{
  Eigen::MatrixXd D(6, 6);
  D << 0, 1, 3, 1, 4, 5,   //
      1, 0, 2, 7, 6, 8,    //
      3, 2, 0, 9, 2, 10,   //
      1, 7, 9, 0, 2, 1.5,  //
      4, 6, 2, 2, 0, 3,    //
      5, 8, 10, 1.5, 3, 0;
  return D;
}
const std::vector<std::string> hand_labels = {"A", "A", "A", "B", "B", "B"};

double json_number(const std::string& text, const std::string& key)
{
  const std::size_t k = text.find("\"" + key + "\"");
  if(k == std::string::npos) return std::nan("");
  const std::size_t colon = text.find(':', k);
  return std::strtod(text.c_str() + colon + 1, nullptr);
}

// ---- independent ports of psbTable.c and psbPlot.c (float arithmetic, as the PSB tools do) ----

struct Rank
{
  int index;
  float value;
};

std::vector<std::vector<Rank>> psb_sorted_rows(const Eigen::MatrixXd& D, bool diagonal_to_flt_max)
{
  const int n = int(D.rows());
  std::vector<std::vector<Rank>> rows(n);
  for(int i = 0; i < n; ++i)
  {
    for(int j = 0; j < n; ++j) rows[i].push_back({j, float(D(i, j))});
    if(diagonal_to_flt_max) rows[i][i].value = FLT_MAX;
    std::sort(rows[i].begin(), rows[i].end(), [](const Rank& a, const Rank& b) {
      return a.value < b.value || (a.value == b.value && a.index < b.index);
    });
  }
  return rows;
}

// psbTable's micro averages (NN FT ST E DCG), classes given as indices 0..C-1 in .cla order.
std::vector<double> psbtable_port(const Eigen::MatrixXd& D, const std::vector<int>& cls)
{
  const int n = int(D.rows());
  const auto ranks = psb_sorted_rows(D, true);
  std::vector<int> size(*std::max_element(cls.begin(), cls.end()) + 1, 0);
  for(int c : cls) ++size[c];
  float mnn = 0, mft = 0, mst = 0, me = 0, mdcg = 0;
  int valid = 0;
  for(int m = 0; m < n; ++m)
  {
    if(size[cls[m]] <= 2) continue;
    const int ft_n = size[cls[m]] - 1;
    const int st_n = ft_n * 2 < n ? ft_n * 2 : n - 1;
    const float nn = cls[ranks[m][0].index] == cls[m] ? 1.f : 0.f;
    int count = 0;
    for(int i = 0; i < ft_n; ++i) count += cls[ranks[m][i].index] == cls[m];
    const float ft = count / float(ft_n);
    for(int i = ft_n; i < st_n; ++i) count += cls[ranks[m][i].index] == cls[m];
    const float st = count / float(ft_n);
    float total = cls[ranks[m][0].index] == cls[m] ? 1.f : 0.f;
    for(int i = 1; i < n - 1; ++i)
      if(cls[ranks[m][i].index] == cls[m]) total += float(1 / (std::log10(double(i + 1)) / 0.3010299957));
    float mx = 1;
    for(int i = 1; i < ft_n; ++i) mx += float(1 / (std::log10(double(i + 1)) / 0.3010299957));
    const int k = n - 1 < 32 ? n - 1 : 32;
    int hits = 0;
    for(int i = 0; i < k; ++i) hits += cls[ranks[m][i].index] == cls[m];
    const float recall = float(hits) / ft_n, precision = float(hits) / k;
    const float e = (recall == 0 || precision == 0) ? 0.f : 2.0f / (1.0f / recall + 1.0f / precision);
    mnn += nn;
    mft += ft;
    mst += st;
    me += e;
    mdcg += total / mx;
    ++valid;
  }
  return {mnn / valid, mft / valid, mst / valid, me / valid, mdcg / valid};
}

// psbPlot's micro-averaged curve at 20 levels (USE_QUERY 1).
std::vector<double> psbplot_port(const Eigen::MatrixXd& D, const std::vector<int>& cls)
{
  const int n = int(D.rows()), SAMPLE = 20, CUTOFF = 2;
  const auto ranks = psb_sorted_rows(D, false);
  std::vector<int> size(*std::max_element(cls.begin(), cls.end()) + 1, 0);
  for(int c : cls) ++size[c];
  std::vector<std::vector<float>> perf(n);
  for(int m = 0; m < n; ++m)
  {
    int count = 0;
    for(int i = 0; i < n; ++i)
      if(cls[m] == cls[ranks[m][i].index])
      {
        perf[m].push_back(float(count + 1) / (i + 1));
        ++count;
      }
  }
  std::vector<double> mean(SAMPLE, 0);
  for(int j = 0; j < SAMPLE; ++j)
  {
    float sum = 0;
    int valid = 0;
    for(int m = 0; m < n; ++m)
    {
      const int bins = int(perf[m].size());
      if(bins < CUTOFF || bins < SAMPLE / float(j + 1)) continue;
      const float xx = (float(j) + 1) / SAMPLE * bins - 1;
      int x1 = int(xx), x2 = x1 + 1;
      const float dx = xx - x1;
      x1 = std::min(std::max(x1, 0), bins - 1);
      x2 = std::min(std::max(x2, 0), bins - 1);
      sum += perf[m][x1] * (1 - dx) + perf[m][x2] * dx;
      ++valid;
    }
    if(valid > 0) mean[j] = sum / valid;
  }
  return mean;
}

} // namespace

// =============================================================================================
// Histogram distances
// =============================================================================================

TEST(HistogramDistances, IdenticalHistogramsAreAtDistanceZero)
{
  const std::vector<double> h = {0.1, 0.0, 0.4, 0.5};
  EXPECT_EQ(CGAL_bof::L1_histogram_distance()(h, h), 0.0);
  EXPECT_EQ(CGAL_bof::L2_histogram_distance()(h, h), 0.0);
  EXPECT_EQ(CGAL_bof::Chi_squared_histogram_distance()(h, h), 0.0);
  EXPECT_EQ(CGAL_bof::Histogram_intersection_distance()(h, h), 0.0);
}

TEST(HistogramDistances, AreSymmetric)
{
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0, 1);
  for(int t = 0; t < 20; ++t)
  {
    std::vector<double> a(12), b(12);
    for(double& x : a) x = u(gen) < 0.3 ? 0 : u(gen);
    for(double& x : b) x = u(gen) < 0.3 ? 0 : u(gen);
    EXPECT_EQ(CGAL_bof::L1_histogram_distance()(a, b), CGAL_bof::L1_histogram_distance()(b, a));
    EXPECT_EQ(CGAL_bof::L2_histogram_distance()(a, b), CGAL_bof::L2_histogram_distance()(b, a));
    EXPECT_EQ(CGAL_bof::Chi_squared_histogram_distance()(a, b), CGAL_bof::Chi_squared_histogram_distance()(b, a));
    EXPECT_EQ(CGAL_bof::Histogram_intersection_distance()(a, b), CGAL_bof::Histogram_intersection_distance()(b, a));
  }
}

TEST(HistogramDistances, HaveKnownValues)
{
  const std::vector<double> a = {0.5, 0.5, 0.0, 0.0};
  const std::vector<double> b = {0.25, 0.25, 0.5, 0.0}; // the last bin is empty in both: 0/0 counts 0
  EXPECT_NEAR(CGAL_bof::L1_histogram_distance()(a, b), 1.0, 1e-15);
  EXPECT_NEAR(CGAL_bof::L2_histogram_distance()(a, b), std::sqrt(0.375), 1e-15);
  // ½ [0.25²/0.75 + 0.25²/0.75 + 0.5²/0.5] = ½ [1/12 + 1/12 + 1/2] = 1/3
  EXPECT_NEAR(CGAL_bof::Chi_squared_histogram_distance()(a, b), 1.0 / 3.0, 1e-15);
  // 1 − (0.25 + 0.25) = 0.5 = ½ L1 on L1-normalised histograms
  EXPECT_NEAR(CGAL_bof::Histogram_intersection_distance()(a, b), 0.5, 1e-15);
  // disjoint normalised histograms: χ² = 1, intersection distance = 1
  const std::vector<double> c = {1, 0}, d = {0, 1};
  EXPECT_NEAR(CGAL_bof::Chi_squared_histogram_distance()(c, d), 1.0, 1e-15);
  EXPECT_NEAR(CGAL_bof::Histogram_intersection_distance()(c, d), 1.0, 1e-15);
  // raw counts: 1 − Σ min / max(Σa, Σb) = 1 − 3/6
  const std::vector<double> e = {3, 3}, f = {0, 4};
  EXPECT_NEAR(CGAL_bof::Histogram_intersection_distance()(e, f), 0.5, 1e-15);
}

TEST(HistogramDistances, AcceptEigenVectorsAndFloatVectors)
{
  Eigen::VectorXd a(3), b(3);
  a << 0.2, 0.3, 0.5;
  b << 0.5, 0.3, 0.2;
  const std::vector<float> fa = {0.2f, 0.3f, 0.5f}, fb = {0.5f, 0.3f, 0.2f};
  EXPECT_NEAR(CGAL_bof::L1_histogram_distance()(a, b), 0.6, 1e-15);
  EXPECT_NEAR(CGAL_bof::L1_histogram_distance()(fa, fb), 0.6, 1e-6);
}

TEST(HistogramDistances, RejectHistogramsOfDifferentSizes)
{
  const std::vector<double> a = {1, 0}, b = {1, 0, 0};
  EXPECT_THROW(CGAL_bof::L1_histogram_distance()(a, b), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::Chi_squared_histogram_distance()(a, b), CGAL_bof::Invalid_input);
}

// =============================================================================================
// Distance matrices
// =============================================================================================

TEST(HistogramDistances, NanOrInfiniteBinIsAnErrorNotADistance)
{
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> good = {0.5, 0.25, 0.25};
  for(const std::vector<double>& bad : {std::vector<double>{inf, 0, 0}, std::vector<double>{0.5, nan, 0.5},
                                        std::vector<double>{-inf, 1, 1}})
  {
    // The intersection of {inf, 0, 0} with `good` would be a finite 1 - 0.5/inf = 1.
    bof_test::expect_numerical_error([&] { CGAL_bof::L1_histogram_distance()(bad, good); }, {"L1 histogram distance", "bin"});
    bof_test::expect_numerical_error([&] { CGAL_bof::L2_histogram_distance()(good, bad); }, {"L2 histogram distance", "bin"});
    bof_test::expect_numerical_error([&] { CGAL_bof::Chi_squared_histogram_distance()(bad, good); }, {"chi-squared"});
    bof_test::expect_numerical_error([&] { CGAL_bof::Histogram_intersection_distance()(good, bad); },
                                     {"histogram intersection distance: the sum of the bins of the second histogram"});
  }
  // Through the distance matrix: the distance's own error reaches the caller.
  const std::vector<std::vector<double>> h = {good, {inf, 0, 0}, good};
  bof_test::expect_numerical_error([&] { CGAL_bof::compute_distance_matrix(h, bp::number_of_threads(2)); }, {"L1 histogram distance"});
}

// ---------------------------------------------------------------- the parallel layer

namespace {

// Counts the iterations running at the same time and the most seen at once.
struct Concurrency_meter
{
  std::atomic<int> active{0}, most{0};
  void enter()
  {
    const int a = ++active;
    int m = most.load();
    while(a > m && !most.compare_exchange_weak(m, a)) {}
  }
  void leave() { --active; }
};

} // namespace

TEST(ParallelLayer, ThrowingIterationReachesTheCallerWithItsTypeForOneTwoAndEightThreads)
{
  for(std::size_t threads : {1u, 2u, 8u})
  {
    std::atomic<std::size_t> ran{0};
    bof_test::expect_numerical_error(
        [&] {
          CGAL_bof::internal::parallel_for(1000, threads, [&](std::size_t i) {
            ++ran;
            if(i == 417) throw CGAL_bof::Numerical_error("test body: iteration " + std::to_string(i) + " failed");
          });
        },
        {"test body: iteration 417 failed"});
    EXPECT_GE(ran.load(), 1u) << threads << " threads";
    EXPECT_THROW(CGAL_bof::internal::parallel_for(64, threads, [](std::size_t i) { if(i == 5) throw std::bad_alloc(); }),
                 std::bad_alloc)
        << threads << " threads";
    // The layer is usable again after a failed loop.
    std::vector<int> v(100, 0);
    CGAL_bof::internal::parallel_for(v.size(), threads, [&](std::size_t i) { v[i] = int(i); });
    for(std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(v[i], int(i));
  }
}

TEST(ParallelLayer, AThrowStopsTheLoopFromHandingOutTheRemainingIterations)
{
  // One thread: the loop stops at the throwing iteration. Two: the other thread finishes at most
  // its current chunk (TBB cancels the rest), far from the 20000 iterations of the loop.
  for(std::size_t threads : {1u, 2u})
  {
    std::atomic<std::size_t> ran{0};
    EXPECT_THROW(CGAL_bof::internal::parallel_for(20000, threads,
                                                  [&](std::size_t i) {
                                                    ++ran;
                                                    if(i == 10) throw CGAL_bof::Invalid_input("x", "y");
                                                    std::this_thread::sleep_for(std::chrono::microseconds(50));
                                                  }),
                 CGAL_bof::Invalid_input);
    if(threads == 1) EXPECT_EQ(ran.load(), 11u);
    else EXPECT_LT(ran.load(), 1000u);
  }
}

TEST(ParallelLayer, ThrowInANestedLoopReachesTheOutermostCaller)
{
  for(std::size_t threads : {1u, 2u, 8u})
    bof_test::expect_invalid_input(
        [&] {
          CGAL_bof::internal::parallel_for(6, threads, [&](std::size_t i) {
            CGAL_bof::internal::parallel_for(50, threads, [&](std::size_t j) {
              if(i == 3 && j == 31) throw CGAL_bof::Invalid_input("inner", "iteration (3, 31)");
            });
          });
        },
        {"inner", "iteration (3, 31)"});
}

TEST(ParallelLayer, NestedLoopsNeverRunMoreThreadsThanTheOutermostRequest)
{
#if defined(CGAL_LINKED_WITH_TBB)
  // Let TBB have many more workers than the machine's cores, so that a layer that started threads
  // of its own for the inner loops (or a new arena per inner loop) would be seen.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 16);
#endif
  for(std::size_t threads : {1u, 2u, 3u})
    for(std::size_t inner_request : {std::size_t(0), threads, std::size_t(8)})
    {
      Concurrency_meter meter;
      std::atomic<int> iterations{0};
      CGAL_bof::internal::parallel_for(8, threads, [&](std::size_t) {
        CGAL_bof::internal::parallel_for(6, inner_request, [&](std::size_t) {
          // Three levels: k-means inside a per-method loop inside a per-model loop.
          CGAL_bof::internal::parallel_chunks(4, 0, [&](std::size_t b, std::size_t e) {
            for(std::size_t k = b; k < e; ++k)
            {
              meter.enter();
              std::this_thread::sleep_for(std::chrono::milliseconds(1));
              ++iterations;
              meter.leave();
            }
          });
        });
      });
      EXPECT_EQ(iterations.load(), 8 * 6 * 4);
      EXPECT_LE(meter.most.load(), int(threads)) << "outer " << threads << ", inner " << inner_request;
#if defined(CGAL_LINKED_WITH_TBB)
      if(threads > 1) EXPECT_GE(meter.most.load(), 2) << "the request of " << threads << " threads was not honoured";
#endif
    }
}

TEST(ParallelLayer, ChunksCoverTheRangeOnceAndOneThreadGetsOneChunk)
{
  for(std::size_t threads : {1u, 2u, 8u})
  {
    std::vector<int> hits(5000, 0);
    std::mutex m;
    std::size_t chunks = 0;
    CGAL_bof::internal::parallel_chunks(hits.size(), threads, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) ++hits[i];
      std::lock_guard<std::mutex> lock(m);
      ++chunks;
    });
    for(int h : hits) ASSERT_EQ(h, 1);
    if(threads == 1) EXPECT_EQ(chunks, 1u);
  }
  CGAL_bof::internal::parallel_chunks(0, 2, [](std::size_t, std::size_t) { FAIL() << "called for an empty range"; });
}

TEST(DistanceMatrix, ADistanceThatThrowsOnOnePairIsAnErrorAtTheCallerForAnyThreadCount)
{
  std::vector<std::vector<double>> h(40, std::vector<double>(4, 0.25));
  for(std::size_t i = 0; i < h.size(); ++i) h[i][0] = double(i);
  auto throwing = [](const std::vector<double>& a, const std::vector<double>& b) -> double {
    if(a[0] == 23 && b[0] == 31) throw CGAL_bof::Invalid_input("test distance", "pair (23, 31)");
    return std::abs(a[0] - b[0]);
  };
  for(int threads : {1, 2, 8})
  {
    bof_test::expect_invalid_input([&] { CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(throwing).number_of_threads(threads)); },
                                   {"test distance", "pair (23, 31)"});
    const std::vector<std::vector<double>> q = {h[23], h[5]};
    bof_test::expect_invalid_input(
        [&] { CGAL_bof::compute_cross_distance_matrix(q, h, bp::histogram_distance(throwing).number_of_threads(threads)); },
        {"pair (23, 31)"});
  }
}

TEST(DistanceMatrix, IsIdenticalWithOneTwoAndThreeThreads)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::vector<double>> h(37, std::vector<double>(16));
  for(auto& x : h)
  {
    double s = 0;
    for(double& v : x) s += (v = u(gen));
    for(double& v : x) v /= s;
  }
  const auto chi2 = CGAL_bof::Chi_squared_histogram_distance();
  const Eigen::MatrixXd D1 = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(chi2).number_of_threads(1));
  const Eigen::MatrixXd D2 = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(chi2).number_of_threads(2));
  const Eigen::MatrixXd D3 = CGAL_bof::compute_distance_matrix(h, bp::histogram_distance(chi2).number_of_threads(3));
  ASSERT_EQ(D1.rows(), 37);
  EXPECT_EQ(std::memcmp(D1.data(), D2.data(), sizeof(double) * 37 * 37), 0);
  EXPECT_EQ(std::memcmp(D1.data(), D3.data(), sizeof(double) * 37 * 37), 0);
  for(int i = 0; i < 37; ++i)
  {
    EXPECT_EQ(D1(i, i), 0.0);
    for(int j = 0; j < 37; ++j) EXPECT_EQ(D1(i, j), D1(j, i));
  }
  EXPECT_EQ(D1(3, 17), chi2(h[3], h[17]));
}

TEST(DistanceMatrix, DefaultsToL1AndAcceptsAnyCallable)
{
  const std::vector<std::vector<double>> h = {{1, 0}, {0, 1}, {0.5, 0.5}};
  const Eigen::MatrixXd D = CGAL_bof::compute_distance_matrix(h);
  EXPECT_NEAR(D(0, 1), 2.0, 1e-15);
  EXPECT_NEAR(D(0, 2), 1.0, 1e-15);
  const std::vector<double> x = {0.0, 1.0, 3.0};
  const Eigen::MatrixXd E =
      CGAL_bof::compute_distance_matrix(x, bp::histogram_distance([](double a, double b) { return std::abs(a - b); }));
  EXPECT_EQ(E(0, 2), 3.0);
  EXPECT_EQ(E(2, 1), 2.0);
}

TEST(DistanceMatrix, CrossMatrixHoldsQueryToDatabaseDistances)
{
  const std::vector<std::vector<double>> q = {{1, 0}, {0.5, 0.5}};
  const std::vector<std::vector<double>> db = {{1, 0}, {0, 1}, {0.25, 0.75}};
  const Eigen::MatrixXd D = CGAL_bof::compute_cross_distance_matrix(q, db, bp::number_of_threads(2));
  ASSERT_EQ(D.rows(), 2);
  ASSERT_EQ(D.cols(), 3);
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 3; ++j) EXPECT_EQ(D(i, j), CGAL_bof::L1_histogram_distance()(q[i], db[j]));
}

TEST(DistanceMatrix, NanDistanceIsAnErrorNamingThePair)
{
  const std::vector<double> x = {0.0, 1.0, 2.0};
  auto bad = [](double a, double b) { return (a == 1.0 || b == 1.0) && a != b ? std::nan("") : std::abs(a - b); };
  try
  {
    CGAL_bof::compute_distance_matrix(x, bp::histogram_distance(bad).number_of_threads(2));
    ADD_FAILURE() << "expected Numerical_error";
  }
  catch(const CGAL_bof::Numerical_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

TEST(DistanceMatrix, InfiniteDistanceIsAnErrorNamingThePair)
{
  const std::vector<double> x = {0.0, 1.0, 2.0};
  auto far = [](double a, double b) { return a + b == 3.0 ? std::numeric_limits<double>::infinity() : std::abs(a - b); };
  bof_test::expect_numerical_error([&] { CGAL_bof::compute_distance_matrix(x, bp::histogram_distance(far).number_of_threads(2)); },
                                   {"compute_distance_matrix: the distance between descriptors 1 and 2 is +inf"});
  bof_test::expect_numerical_error([&] { CGAL_bof::compute_cross_distance_matrix(x, x, bp::histogram_distance(far).number_of_threads(1)); },
                                   {"compute_cross_distance_matrix: the distance between descriptors 1 and 2 is +inf"});
}

TEST(DistanceMatrix, ReportsProgressOncePerRow)
{
  const std::vector<double> x(23, 1.0);
  std::atomic<std::size_t> calls(0), last_total(0);
  auto progress = [&](std::size_t, std::size_t total) {
    ++calls;
    last_total = total;
  };
  CGAL_bof::compute_distance_matrix(
      x, bp::histogram_distance([](double a, double b) { return std::abs(a - b); }).number_of_threads(2).progress_callback(progress));
  EXPECT_EQ(calls.load(), 23u);
  EXPECT_EQ(last_total.load(), 23u);
}

// =============================================================================================
// Evaluation: PSB (psbTable) convention
// =============================================================================================

TEST(EvaluateRetrieval, HandMadeMatrixGivesKnownPsbScoresIncludingTies)
{
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(hand_matrix(), hand_labels);
  ASSERT_EQ(s.per_query.size(), 6u);
  const double l3 = 1.0 / std::log2(3.0);
  // Query 0: ranking 1(A) 3(B) [tie at 1, broken by index] 2(A) 4 5 -> relevance 1 0 1 0 0, c = 2.
  const CGAL_bof::Retrieval_measures& q0 = s.per_query[0].scores;
  EXPECT_EQ(q0.nn, 1.0);
  EXPECT_DOUBLE_EQ(q0.ft, 0.5);
  EXPECT_DOUBLE_EQ(q0.st, 1.0);                       // first min(4, 5) = 4 results hold both
  EXPECT_DOUBLE_EQ(q0.e, 2.0 / (1.0 / 1.0 + 5.0 / 2.0)); // K = min(32, 5) = 5: P = 2/5, R = 1
  EXPECT_DOUBLE_EQ(q0.dcg, (1.0 + l3) / 2.0);          // ideal: 1 + 1/log2(2)
  // Query 4: ranking 2(A) 3(B) [tie at 2, broken by index] 5(B) 0(A) 1(A) -> 0 1 1 0 0.
  const CGAL_bof::Retrieval_measures& q4 = s.per_query[4].scores;
  EXPECT_EQ(q4.nn, 0.0);
  EXPECT_DOUBLE_EQ(q4.ft, 0.5);
  EXPECT_DOUBLE_EQ(q4.st, 1.0);
  EXPECT_DOUBLE_EQ(q4.e, 2.0 / 3.5);
  EXPECT_DOUBLE_EQ(q4.dcg, (1.0 + l3) / 2.0);
  // Query 3: ranking 0(A,1) 5(B,1.5) 4(B,2) 1(A,7) 2(A,9) -> 0 1 1 0 0.
  EXPECT_EQ(s.per_query[3].scores.nn, 0.0);
  EXPECT_DOUBLE_EQ(s.per_query[3].scores.ft, 0.5);
  // Query 1: ranking 0(A,1) 2(A,2) 4(B,6) 3(B,7) 5(B,8) -> 1 1 0 0 0: perfect.
  EXPECT_EQ(s.per_query[1].scores.nn, 1.0);
  EXPECT_DOUBLE_EQ(s.per_query[1].scores.ft, 1.0);
  EXPECT_DOUBLE_EQ(s.per_query[1].scores.dcg, 1.0);
  // Micro average = mean over the 6 queries; per class = mean over the class.
  double nn = 0, ft = 0;
  for(const auto& q : s.per_query) nn += q.scores.nn, ft += q.scores.ft;
  EXPECT_DOUBLE_EQ(s.nn, nn / 6);
  EXPECT_DOUBLE_EQ(s.ft, ft / 6);
  ASSERT_EQ(s.per_class.size(), 2u);
  EXPECT_EQ(s.per_class[0].name, "A");
  EXPECT_EQ(s.per_class[0].size, 3u);
  EXPECT_DOUBLE_EQ(s.per_class[0].scores.nn,
                   (s.per_query[0].scores.nn + s.per_query[1].scores.nn + s.per_query[2].scores.nn) / 3);
  EXPECT_DOUBLE_EQ(s.macro.nn, (s.per_class[0].scores.nn + s.per_class[1].scores.nn) / 2);
  EXPECT_EQ(s.number_of_counted_queries, 6u);
  EXPECT_FALSE(s.include_query);
  EXPECT_EQ(s.e_measure_cutoff, 32u);
}

TEST(EvaluateRetrieval, HandMadeMatrixGivesKnownPaperScores)
{
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(hand_matrix(), hand_labels, bp::include_query(true));
  EXPECT_TRUE(s.include_query);
  EXPECT_EQ(s.e_measure_cutoff, 10u);
  // Query 0: list q 1 3 2 4 5 -> 1 1 0 1 0 0, |C| = 3.
  const CGAL_bof::Retrieval_measures& q0 = s.per_query[0].scores;
  EXPECT_EQ(q0.nn, 1.0); // first result other than the query
  EXPECT_DOUBLE_EQ(q0.ft, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(q0.st, 1.0);
  EXPECT_DOUBLE_EQ(q0.e, 2.0 / 3.0); // K = min(10, 6) = 6: P = 1/2, R = 1
  const double ideal = 1.0 + 1.0 + 1.0 / std::log2(3.0);
  EXPECT_DOUBLE_EQ(q0.dcg, (1.0 + 1.0 + 0.5) / ideal);
  // Query 4: list q 2 3 5 0 1 -> 1 0 1 1 0 0; NN skips the query and is 0.
  const CGAL_bof::Retrieval_measures& q4 = s.per_query[4].scores;
  EXPECT_EQ(q4.nn, 0.0);
  EXPECT_DOUBLE_EQ(q4.ft, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(q4.st, 1.0);
  EXPECT_DOUBLE_EQ(q4.dcg, (1.0 + 1.0 / std::log2(3.0) + 0.5) / ideal);
}

TEST(EvaluateRetrieval, TiesAreBrokenByModelIndex)
{
  // Every distance equal: the ranking is the index order, for both conventions.
  const Eigen::MatrixXd D = Eigen::MatrixXd::Ones(6, 6) - Eigen::MatrixXd::Identity(6, 6);
  const std::vector<int> labels = {0, 1, 1, 0, 0, 1};
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
  // query 0 ranks 1 2 3 4 5 -> classes 1 1 0 0 1: NN 0, FT hits(2) = 0
  EXPECT_EQ(s.per_query[0].scores.nn, 0.0);
  EXPECT_EQ(s.per_query[0].scores.ft, 0.0);
  // query 3 ranks 0 1 2 4 5 -> 0 1 1 0 1: NN 1, FT 1/2
  EXPECT_EQ(s.per_query[3].scores.nn, 1.0);
  EXPECT_EQ(s.per_query[3].scores.ft, 0.5);
  // query 5 ranks 0 1 2 3 4 -> 0 1 1 0 0: NN 0, FT 1/2, ST = hits(4)/2 = 1
  EXPECT_EQ(s.per_query[5].scores.nn, 0.0);
  EXPECT_EQ(s.per_query[5].scores.ft, 0.5);
  EXPECT_EQ(s.per_query[5].scores.st, 1.0);
}

TEST(EvaluateRetrieval, PerfectMatrixGivesOneAndTheMaximalEMeasure)
{
  // 4 classes of 10 models: within-class distance 1, across 10.
  const std::size_t C = 4, M = 10, N = C * M;
  Eigen::MatrixXd D(N, N);
  for(std::size_t i = 0; i < N; ++i)
    for(std::size_t j = 0; j < N; ++j) D(i, j) = i == j ? 0.0 : (i / M == j / M ? 1.0 : 10.0);
  const auto labels = labels_of(C, M);
  const CGAL_bof::Retrieval_scores psb = CGAL_bof::evaluate_retrieval(D, labels);
  EXPECT_DOUBLE_EQ(psb.nn, 1.0);
  EXPECT_DOUBLE_EQ(psb.ft, 1.0);
  EXPECT_DOUBLE_EQ(psb.st, 1.0);
  EXPECT_DOUBLE_EQ(psb.dcg, 1.0);
  // K = 32, c = 9: E_max = 2 c / (K + c) = 18/41
  EXPECT_DOUBLE_EQ(psb.e, 18.0 / 41.0);
  const CGAL_bof::Retrieval_scores paper = CGAL_bof::evaluate_retrieval(D, labels, bp::include_query(true));
  EXPECT_DOUBLE_EQ(paper.nn, 1.0);
  EXPECT_DOUBLE_EQ(paper.ft, 1.0);
  EXPECT_DOUBLE_EQ(paper.st, 1.0);
  EXPECT_DOUBLE_EQ(paper.e, 1.0); // K = 10 = |C|
  EXPECT_DOUBLE_EQ(paper.dcg, 1.0);
  // The paper's 25-model setting: perfect classes have E = 2/3 (the 0.6667 of its Table 1).
  Eigen::MatrixXd D5(25, 25);
  for(int i = 0; i < 25; ++i)
    for(int j = 0; j < 25; ++j) D5(i, j) = i == j ? 0.0 : (i / 5 == j / 5 ? 1.0 : 10.0);
  const CGAL_bof::Retrieval_scores p5 = CGAL_bof::evaluate_retrieval(D5, labels_of(5, 5), bp::include_query(true));
  EXPECT_DOUBLE_EQ(p5.e, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(p5.st, 1.0);
  // ... and the PSB E on 25 models is at most 2·(4/24)/(4/24 + 1) = 0.2857 (anchors.md §4.3).
  const CGAL_bof::Retrieval_scores s5 = CGAL_bof::evaluate_retrieval(D5, labels_of(5, 5));
  EXPECT_DOUBLE_EQ(s5.e, 2.0 / 7.0);
}

TEST(EvaluateRetrieval, PaperConventionOnFiveClassesOfFiveHasEEqualTwoThirdsST)
{
  for(unsigned seed = 1; seed <= 5; ++seed)
  {
    const Eigen::MatrixXd D = noisy_class_matrix(5, 5, 1.0, seed);
    const auto labels = labels_of(5, 5);
    const CGAL_bof::Retrieval_scores paper = CGAL_bof::evaluate_retrieval(D, labels, bp::include_query(true));
    const CGAL_bof::Retrieval_scores psb = CGAL_bof::evaluate_retrieval(D, labels);
    for(std::size_t q = 0; q < 25; ++q)
    {
      const auto& p = paper.per_query[q].scores;
      EXPECT_NEAR(p.e, 2.0 / 3.0 * p.st, 1e-12) << "query " << q;
      // FT counts the query: FT_paper = (1 + 4 FT_psb) / 5; NN is the same first other result.
      EXPECT_NEAR(p.ft, (1.0 + 4.0 * psb.per_query[q].scores.ft) / 5.0, 1e-12);
      EXPECT_EQ(p.nn, psb.per_query[q].scores.nn);
    }
    EXPECT_NEAR(paper.e, 2.0 / 3.0 * paper.st, 1e-12);
    // Per class (5 queries of hits/5 each), FT and ST are multiples of 1/25 (the paper's Table 1
    // rows 0.44, 0.64, 0.68, ...); the overall averages are multiples of 1/125.
    for(const auto& c : paper.per_class)
    {
      EXPECT_NEAR(c.scores.e, 2.0 / 3.0 * c.scores.st, 1e-12);
      for(double v : {c.scores.ft, c.scores.st})
        EXPECT_NEAR(v * 25, std::round(v * 25), 1e-9) << v << " is not a multiple of 1/25";
    }
    for(double v : {paper.ft, paper.st}) EXPECT_NEAR(v * 125, std::round(v * 125), 1e-9) << v;
  }
}

TEST(EvaluateRetrieval, SkipsMiscClassesAndClassesOfAtMostTwoModelsLikePsbTable)
{
  // classes: big (4), pair (2), misc (3), single (1)
  const std::vector<std::string> labels = {"big", "big", "big", "big", "pair", "pair", "misc", "misc", "misc", "single"};
  const Eigen::MatrixXd D = random_matrix(labels.size(), 7);
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
  EXPECT_EQ(s.number_of_counted_queries, 4u);
  EXPECT_EQ(s.number_of_counted_classes, 1u);
  ASSERT_EQ(s.per_class.size(), 4u);
  EXPECT_TRUE(s.per_class[0].counted);
  EXPECT_FALSE(s.per_class[1].counted);
  EXPECT_TRUE(s.per_class[2].misc);
  EXPECT_FALSE(s.per_class[2].counted);
  EXPECT_FALSE(s.per_class[3].counted);
  double nn = 0, dcg = 0;
  for(int q = 0; q < 4; ++q) nn += s.per_query[q].scores.nn, dcg += s.per_query[q].scores.dcg;
  EXPECT_DOUBLE_EQ(s.nn, nn / 4);
  EXPECT_DOUBLE_EQ(s.dcg, dcg / 4);
  EXPECT_DOUBLE_EQ(s.macro.dcg, s.per_class[0].scores.dcg);
  // psbPlot keeps the class of 2 in its micro average (its CUTOFF test is cSize < 2), drops
  // misc and the singleton: at recall 1 (cSize >= 1) 4 + 2 queries are averaged.
  EXPECT_EQ(s.pr_curve.number_of_queries.back(), 6u);
  // recall 0.5 needs cSize >= 2: same 6 queries; recall 0.25 needs cSize >= 4: the 4 "big" ones.
  EXPECT_EQ(s.pr_curve.number_of_queries[9], 6u);
  EXPECT_EQ(s.pr_curve.number_of_queries[4], 4u);
  EXPECT_EQ(s.pr_curve.number_of_queries[0], 0u); // recall 0.05 needs cSize >= 20
  EXPECT_EQ(s.pr_curve.precision[0], 0.0);         // as psbPlot writes it
  // The "-1" class name (PSBClaParse's MISC_CLASS) is skipped too.
  std::vector<std::string> l2 = labels;
  for(auto& l : l2)
    if(l == "misc") l = "-1";
  const CGAL_bof::Retrieval_scores s2 = CGAL_bof::evaluate_retrieval(D, l2);
  EXPECT_EQ(s2.nn, s.nn);
  EXPECT_TRUE(s2.per_class[2].misc);
}

TEST(EvaluateRetrieval, SecondTierIsCappedByTheListLength)
{
  // A class of 5 in 6 models: 2(|C| − 1) = 8 > N − 1 = 5, so ST looks at the 5 results.
  const std::vector<std::string> labels = {"a", "a", "a", "a", "a", "b"};
  const Eigen::MatrixXd D = random_matrix(6, 5);
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
  for(int q = 0; q < 5; ++q) EXPECT_DOUBLE_EQ(s.per_query[q].scores.st, 1.0); // all 4 relevant among the 5
}

TEST(EvaluateRetrieval, EMeasureCutoffIsANamedParameter)
{
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(hand_matrix(), hand_labels, bp::e_measure_cutoff(2));
  EXPECT_EQ(s.e_measure_cutoff, 2u);
  // query 0: first 2 = 1(A) 3(B): h = 1, P = 1/2, R = 1/2 -> E = 1/2
  EXPECT_DOUBLE_EQ(s.per_query[0].scores.e, 0.5);
  // query 4: first 2 = 2(A) 3(B): E = 1/2
  EXPECT_DOUBLE_EQ(s.per_query[4].scores.e, 0.5);
}

TEST(EvaluateRetrieval, AcceptsFloatMatricesAndNestedVectors)
{
  const Eigen::MatrixXd D = noisy_class_matrix(3, 6, 2.0, 9);
  const auto labels = labels_of(3, 6);
  const CGAL_bof::Retrieval_scores a = CGAL_bof::evaluate_retrieval(D, labels);
  std::vector<std::vector<double>> nested(D.rows(), std::vector<double>(D.cols()));
  for(int i = 0; i < D.rows(); ++i)
    for(int j = 0; j < D.cols(); ++j) nested[i][j] = D(i, j);
  const CGAL_bof::Retrieval_scores b = CGAL_bof::evaluate_retrieval(nested, labels);
  EXPECT_EQ(a.nn, b.nn);
  EXPECT_EQ(a.ft, b.ft);
  EXPECT_EQ(a.dcg, b.dcg);
  const Eigen::MatrixXf F = D.cast<float>();
  const CGAL_bof::Retrieval_scores c = CGAL_bof::evaluate_retrieval(F, labels);
  EXPECT_DOUBLE_EQ(c.ft, a.ft); // no two entries of this matrix round to the same float
}

TEST(EvaluateRetrieval, RejectsBadInputWithClearErrors)
{
  const std::vector<std::string> two = {"a", "a"};
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(CGAL_bof::evaluate_retrieval(D, two), CGAL_bof::Invalid_input); // 2 labels, 3 models
  EXPECT_THROW(CGAL_bof::evaluate_retrieval(Eigen::MatrixXd::Zero(3, 4), std::vector<int>{0, 0, 0}),
               CGAL_bof::Invalid_input); // not square
  D(1, 2) = std::nan("");
  try
  {
    CGAL_bof::evaluate_retrieval(D, std::vector<int>{0, 0, 0});
    ADD_FAILURE() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    EXPECT_NE(std::string(e.what()).find("(1, 2)"), std::string::npos) << e.what();
  }
  // every class has at most 2 models: nothing can be scored
  EXPECT_THROW(CGAL_bof::evaluate_retrieval(random_matrix(4, 1), std::vector<int>{0, 0, 1, 1}), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::evaluate_retrieval(random_matrix(4, 1), std::vector<int>{0, 0, 0, 1}, bp::e_measure_cutoff(0)),
               CGAL_bof::Invalid_input);
}

// =============================================================================================
// Precision-recall (psbPlot)
// =============================================================================================

TEST(PrecisionRecall, PerfectRankingHasPrecisionOneAtEveryLevel)
{
  const std::size_t C = 3, M = 20, N = C * M;
  Eigen::MatrixXd D(N, N);
  for(std::size_t i = 0; i < N; ++i)
    for(std::size_t j = 0; j < N; ++j) D(i, j) = i == j ? 0.0 : (i / M == j / M ? 1.0 + 0.01 * double((i + j) % 7) : 5.0);
  for(bool paper : {false, true})
  {
    const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels_of(C, M), bp::include_query(paper));
    ASSERT_EQ(s.pr_curve.size(), 20u);
    for(std::size_t j = 0; j < 20; ++j)
    {
      EXPECT_DOUBLE_EQ(s.pr_curve.recall[j], double(j + 1) / 20);
      EXPECT_EQ(s.pr_curve.number_of_queries[j], N);
      EXPECT_DOUBLE_EQ(s.pr_curve.precision[j], 1.0) << "level " << j;
      EXPECT_DOUBLE_EQ(s.macro_pr_curve.precision[j], 1.0);
    }
    for(const auto& c : s.per_class) EXPECT_DOUBLE_EQ(c.pr_curve.precision[19], 1.0);
  }
}

TEST(PrecisionRecall, SmallClassesLeaveLowRecallLevelsUndefined)
{
  Eigen::MatrixXd D5(25, 25);
  for(int i = 0; i < 25; ++i)
    for(int j = 0; j < 25; ++j) D5(i, j) = i == j ? 0.0 : (i / 5 == j / 5 ? 1.0 : 10.0);
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D5, labels_of(5, 5), bp::number_of_recall_levels(20));
  // cSize = 5: levels j with 5·j < 20 (recall 0.05, 0.10, 0.15) have no data point.
  for(std::size_t j = 0; j < 3; ++j) EXPECT_FALSE(s.pr_curve.is_defined(j));
  for(std::size_t j = 3; j < 20; ++j)
  {
    EXPECT_TRUE(s.pr_curve.is_defined(j));
    EXPECT_DOUBLE_EQ(s.pr_curve.precision[j], 1.0);
  }
}

TEST(PrecisionRecall, InterpolatesLinearlyBetweenRelevantRanks)
{
  // One class of 4 in 8 models; query 0's list (query included, first): 0 x 1 x x 2 3 ...
  // relevant at ranks 1, 3, 6, 7 -> P = 1, 2/3, 1/2, 4/7.
  const std::vector<int> labels = {0, 0, 0, 0, 1, 1, 1, 1};
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(8, 8, 100.0);
  const int order[7] = {4, 1, 5, 6, 2, 3, 7}; // ranks 2..8 of query 0
  for(int r = 0; r < 7; ++r) D(0, order[r]) = 1.0 + r;
  D(0, 0) = 0;
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels, bp::number_of_recall_levels(8));
  // S = 8, cSize = 4: level j -> x = j/2 − 1; P(j=2) = P_1 = 1, P(j=3) = (P_1 + P_2)/2, P(j=8) = P_4
  // Only query 0 is checked through its class curve: the other rows are constant (index order).
  const double P[4] = {1.0, 2.0 / 3.0, 0.5, 4.0 / 7.0};
  // Per-query curves are not stored; rebuild query 0 alone with a one-query external evaluation.
  const Eigen::MatrixXd row = D.row(0);
  const CGAL_bof::Retrieval_scores e = CGAL_bof::evaluate_query_retrieval(row, std::vector<int>{0}, labels,
                                                                          std::vector<std::size_t>{0},
                                                                          bp::number_of_recall_levels(8));
  EXPECT_FALSE(e.pr_curve.is_defined(0)); // 4·1 < 8
  EXPECT_DOUBLE_EQ(e.pr_curve.precision[1], P[0]);
  EXPECT_DOUBLE_EQ(e.pr_curve.precision[2], (P[0] + P[1]) / 2);
  EXPECT_DOUBLE_EQ(e.pr_curve.precision[3], P[1]);
  EXPECT_DOUBLE_EQ(e.pr_curve.precision[4], (P[1] + P[2]) / 2);
  EXPECT_DOUBLE_EQ(e.pr_curve.precision[7], P[3]);
  EXPECT_EQ(s.pr_curve.number_of_queries[7], 8u);
}

TEST(PrecisionRecall, MatchesAnIndependentPortOfPsbPlot)
{
  const Eigen::MatrixXd D = noisy_class_matrix(4, 9, 1.5, 21);
  std::vector<int> cls;
  for(int i = 0; i < 36; ++i) cls.push_back(i / 9);
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D.cast<float>(), cls);
  const std::vector<double> port = psbplot_port(D, cls);
  for(std::size_t j = 0; j < 20; ++j) EXPECT_NEAR(s.pr_curve.precision[j], port[j], 2e-6) << "level " << j;
  const std::vector<double> table = psbtable_port(D, cls);
  EXPECT_NEAR(s.nn, table[0], 1e-6);
  EXPECT_NEAR(s.ft, table[1], 1e-6);
  EXPECT_NEAR(s.st, table[2], 1e-6);
  EXPECT_NEAR(s.e, table[3], 1e-6);
  EXPECT_NEAR(s.dcg, table[4], 1e-6);
}

// =============================================================================================
// Queries that are not in the database
// =============================================================================================

TEST(QueryRetrieval, ExcludingEachQueryFromItsOwnRowReproducesDatabaseEvaluation)
{
  const Eigen::MatrixXd D = noisy_class_matrix(4, 6, 1.2, 31);
  const auto labels = labels_of(4, 6);
  std::vector<std::size_t> self(24);
  for(std::size_t i = 0; i < 24; ++i) self[i] = i;
  for(bool paper : {false, true})
  {
    const auto a = CGAL_bof::evaluate_retrieval(D, labels, bp::include_query(paper));
    const auto b = CGAL_bof::evaluate_query_retrieval(D, labels, labels, self, bp::include_query(paper));
    EXPECT_DOUBLE_EQ(a.nn, b.nn);
    EXPECT_DOUBLE_EQ(a.ft, b.ft);
    EXPECT_DOUBLE_EQ(a.st, b.st);
    EXPECT_DOUBLE_EQ(a.e, b.e);
    EXPECT_DOUBLE_EQ(a.dcg, b.dcg);
    for(std::size_t j = 0; j < 20; ++j) EXPECT_DOUBLE_EQ(a.pr_curve.precision[j], b.pr_curve.precision[j]);
    for(std::size_t c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(a.per_class[c].scores.ft, b.per_class[c].scores.ft);
  }
}

TEST(QueryRetrieval, ExternalQueryCountsAllDatabaseModelsOfItsClass)
{
  // Database: 3 of class A, 3 of class B. One query of class A, not excluded: c = 3, |C| = 4.
  const std::vector<std::string> db = {"A", "B", "A", "B", "A", "B"};
  Eigen::MatrixXd Q(1, 6);
  Q << 1, 2, 3, 4, 5, 6; // ranking: A B A B A B -> 1 0 1 0 1 0
  const auto s = CGAL_bof::evaluate_query_retrieval(Q, std::vector<std::string>{"A"}, db, {});
  ASSERT_EQ(s.per_query.size(), 1u);
  EXPECT_EQ(s.per_query[0].class_size, 4u);
  EXPECT_EQ(s.per_query[0].relevant, 3u);
  EXPECT_DOUBLE_EQ(s.nn, 1.0);
  EXPECT_DOUBLE_EQ(s.ft, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.st, 1.0); // min(6, 6)
  EXPECT_DOUBLE_EQ(s.e, 2.0 / (1.0 + 2.0)); // K = 6: P = 1/2, R = 1
  // Excluding database model 0 (the query's original): c = 2.
  const auto x = CGAL_bof::evaluate_query_retrieval(Q, std::vector<std::string>{"A"}, db, {0});
  EXPECT_EQ(x.per_query[0].relevant, 2u);
  EXPECT_DOUBLE_EQ(x.nn, 0.0); // B first
  EXPECT_DOUBLE_EQ(x.ft, 0.5);
  EXPECT_EQ(x.per_class[0].size, 3u);
  EXPECT_THROW(CGAL_bof::evaluate_query_retrieval(Q, std::vector<std::string>{"A"}, db, {6}), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::evaluate_query_retrieval(Q, std::vector<std::string>{"A", "B"}, db, {}), CGAL_bof::Invalid_input);
}

// =============================================================================================
// PSB binary matrix
// =============================================================================================

TEST(PsbMatrix, RoundTripKeepsFloatValues)
{
  const Eigen::MatrixXd D = random_matrix(7, 4) * 3.0;
  const std::string file = scratch("round_trip.matrix");
  CGAL_bof::write_psb_matrix(file, D);
  EXPECT_EQ(std::filesystem::file_size(file), 4u * 7 * 7);
  const Eigen::MatrixXd R = CGAL_bof::read_psb_matrix(file, 7);
  ASSERT_EQ(R.rows(), 7);
  for(int i = 0; i < 7; ++i)
    for(int j = 0; j < 7; ++j) EXPECT_EQ(R(i, j), double(float(D(i, j))));
  const Eigen::MatrixXd R2 = CGAL_bof::read_psb_matrix(file); // size inferred
  EXPECT_EQ(R2.rows(), 7);
  EXPECT_TRUE(R2 == R);
}

TEST(PsbMatrix, IsRowMajorLittleEndianFloat32)
{
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2, 2);
  D(0, 1) = 1.0; // second float of the file
  const std::string file = scratch("layout.matrix");
  CGAL_bof::write_psb_matrix(file, D);
  std::ifstream in(file, std::ios::binary);
  unsigned char bytes[16];
  in.read(reinterpret_cast<char*>(bytes), 16);
  const unsigned char one[4] = {0x00, 0x00, 0x80, 0x3F};
  EXPECT_EQ(std::memcmp(bytes + 4, one, 4), 0);
  EXPECT_EQ(bytes[8], 0);
}

TEST(PsbMatrix, WrongFileSizeIsAClearError)
{
  const std::string file = scratch("bad_size.matrix");
  CGAL_bof::write_psb_matrix(file, random_matrix(5, 1));
  try
  {
    CGAL_bof::read_psb_matrix(file, 6);
    ADD_FAILURE() << "expected Invalid_input";
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    const std::string w = e.what();
    EXPECT_NE(w.find(file), std::string::npos) << w;
    EXPECT_NE(w.find("100 bytes"), std::string::npos) << w;
    EXPECT_NE(w.find("144"), std::string::npos) << w;
    EXPECT_NE(w.find("5 models"), std::string::npos) << w;
  }
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << "0123456789";
  }
  EXPECT_THROW(CGAL_bof::read_psb_matrix(file), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::read_psb_matrix(scratch("does_not_exist.matrix"), 3), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::write_psb_matrix(file, Eigen::MatrixXd::Zero(2, 3)), CGAL_bof::Invalid_input);
  // Beyond float32: a finite 1e300 became +inf silently; +inf is rejected too (in the file an
  // overflow could not be told from a meant +inf). An error naming the entry.
  for(double bad : {1e300, std::numeric_limits<double>::infinity()})
  {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
    D(2, 1) = bad;
    try
    {
      CGAL_bof::write_psb_matrix(file, D);
      ADD_FAILURE() << "no error for " << bad;
    }
    catch(const CGAL_bof::Invalid_input& e)
    {
      EXPECT_NE(std::string(e.what()).find("entry (2, 1)"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("float32"), std::string::npos) << e.what();
    }
  }
}

// =============================================================================================
// The external reference: psbTable semantics on the ShapeDNA matrix of shrec10_nonrigid
// =============================================================================================

TEST(ReferenceScores, ShapeDnaMatrixReproducesPsbTableScores)
{
  const std::string matrix = reference_dir() + "/shapedna_shrec10_nonrigid.matrix";
  const std::string json = reference_dir() + "/shapedna_shrec10_nonrigid.scores.json";
  const std::string cla = data_dir() + "/shrec10_nonrigid/shrec10_nonrigid.cla";
  if(!file_exists(matrix) || !file_exists(json) || !file_exists(cla))
    GTEST_SKIP() << "reference files not found (" << matrix << ", " << json << ", " << cla
                 << "); set BOF_REFERENCE_DIR / BOF_DATA_DIR";
  const CGAL_bof::Classification c = CGAL_bof::read_cla(cla);
  std::vector<std::string> labels; // .cla order, class by class: the matrix order
  for(const auto& k : c.classes)
    for(std::size_t i = 0; i < k.models.size(); ++i) labels.push_back(k.name);
  ASSERT_EQ(labels.size(), 200u);
  const Eigen::MatrixXd D = CGAL_bof::read_psb_matrix(matrix, labels.size());
  std::ifstream in(json);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const CGAL_bof::Retrieval_scores s = CGAL_bof::evaluate_retrieval(D, labels);
  const double tol = 1e-6; // float precision of the matrix and of psbTable
  std::printf("  reference  nn %.10f ft %.10f st %.10f e %.10f dcg %.10f\n", json_number(text, "nn"),
              json_number(text, "ft"), json_number(text, "st"), json_number(text, "e"), json_number(text, "dcg"));
  std::printf("  CGAL_bof   nn %.10f ft %.10f st %.10f e %.10f dcg %.10f\n", s.nn, s.ft, s.st, s.e, s.dcg);
  EXPECT_NEAR(s.nn, json_number(text, "nn"), tol);
  EXPECT_NEAR(s.ft, json_number(text, "ft"), tol);
  EXPECT_NEAR(s.st, json_number(text, "st"), tol);
  EXPECT_NEAR(s.e, json_number(text, "e"), tol);
  EXPECT_NEAR(s.dcg, json_number(text, "dcg"), tol);
  EXPECT_EQ(s.number_of_counted_queries, 200u);
  EXPECT_EQ(s.per_class.size(), 10u);
  EXPECT_EQ(s.per_class[0].name, "ants");
  // The same matrix through independent float ports of psbTable and psbPlot.
  std::vector<int> cls;
  for(std::size_t k = 0; k < c.classes.size(); ++k)
    for(std::size_t i = 0; i < c.classes[k].models.size(); ++i) cls.push_back(int(k));
  const std::vector<double> table = psbtable_port(D, cls);
  EXPECT_NEAR(s.dcg, table[4], tol);
  EXPECT_NEAR(s.e, table[3], tol);
  const std::vector<double> plot = psbplot_port(D, cls);
  for(std::size_t j = 0; j < 20; ++j) EXPECT_NEAR(s.pr_curve.precision[j], plot[j], 2e-6) << "level " << j;
}

// =============================================================================================
// Precision-recall writers
// =============================================================================================

TEST(PrCurveWriters, SvgHasAxesLegendAndOneCurvePerMethod)
{
  const auto s1 = CGAL_bof::evaluate_retrieval(noisy_class_matrix(5, 5, 1.0, 1), labels_of(5, 5));
  const auto s2 = CGAL_bof::evaluate_retrieval(noisy_class_matrix(5, 5, 3.0, 2), labels_of(5, 5));
  const CGAL_bof::Named_precision_recall_curves curves = {{"bof", s1.pr_curve}, {"icc <test> & co", s2.pr_curve}};
  std::ostringstream svg;
  CGAL_bof::write_pr_curves_svg(svg, curves, "shrec10_subset25");
  const std::string t = svg.str();
  EXPECT_EQ(t.rfind("<?xml", 0), 0u);
  EXPECT_NE(t.find("<svg"), std::string::npos);
  EXPECT_NE(t.find(">Recall</text>"), std::string::npos);
  EXPECT_NE(t.find(">Precision</text>"), std::string::npos);
  EXPECT_NE(t.find(">shrec10_subset25</text>"), std::string::npos);
  EXPECT_NE(t.find("icc &lt;test&gt; &amp; co"), std::string::npos);
  EXPECT_EQ(t.find("icc <test>"), std::string::npos);
  std::size_t polylines = 0;
  for(std::size_t p = t.find("<polyline"); p != std::string::npos; p = t.find("<polyline", p + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);
  EXPECT_NE(t.find("</svg>"), std::string::npos);
  const std::string file = scratch("pr_curves.svg");
  CGAL_bof::write_pr_curves_svg(file, curves);
  EXPECT_GT(std::filesystem::file_size(file), 1000u);
}

TEST(PrCurveWriters, CsvListsDefinedLevelsOfEveryMethod)
{
  Eigen::MatrixXd D5(25, 25);
  for(int i = 0; i < 25; ++i)
    for(int j = 0; j < 25; ++j) D5(i, j) = i == j ? 0.0 : (i / 5 == j / 5 ? 1.0 : 10.0);
  const auto s = CGAL_bof::evaluate_retrieval(D5, labels_of(5, 5));
  const CGAL_bof::Named_precision_recall_curves curves = {{"a", s.pr_curve}, {"b,c", s.pr_curve}};
  std::ostringstream csv;
  CGAL_bof::write_pr_curves_csv(csv, curves);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "method,recall,precision");
  std::size_t rows = 0;
  while(std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 2u * 17u); // levels 0.05..0.15 are undefined for classes of 5
  EXPECT_NE(csv.str().find("\"b,c\",0.2,1\n"), std::string::npos) << csv.str();
}
