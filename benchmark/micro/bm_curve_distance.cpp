// Stage 5 micro-benchmarks: the elastic closed-curve distance, T = 100, one core.
//
// 1. Google Benchmark timings (per pair, cycling over a fixed set of pairs): fast mode,
//    exhaustive mode, the literal reference procedure, align_to() with a reused workspace, and the
//    building blocks (shift scan, dynamic programmes, Karcher mean).
// 2. Then a driver over `--pairs=N` random pairs (default 300): per-pair time of the fast and of
//    the exhaustive mode (median, ratio), and how often the fast distance exceeds the exhaustive
//    one by more than 1%. Targets (issue 4): fast ≤ 3 ms per pair, ≥ 50× faster than exhaustive,
//    within 1% of it on ≥ 95% of the pairs.
//
// Options (besides Google Benchmark's --benchmark_*): --pairs=N, --no-driver, --driver-only,
// --seed=S. Run on an otherwise idle machine: timings on a shared machine are inflated.
//
// Curves: synthetic stand-ins for level curves of articulated shapes, generated like a level
// curve is extracted from a coarse mesh: a smooth loop is cut at 16–80 "edge crossings" (with
// a small jitter), then resampled uniformly in arc length to T = 100 samples, centred, unit
// length, randomly rotated and with a random start point. Families: near-circular, slightly
// non-planar limb sections (45%); elongated and bent loops around a body (35%); generic random
// smooth loops (20%).
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/Curve_distance/internal/dp_grid.h>
#include <CGAL_bof/Curve_distance/internal/kabsch.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline.h>
#include <CGAL_bof/Curve_distance/internal/synthetic_closed_curves.h>
#include <CGAL_bof/Curve_distance/karcher_mean.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

namespace bi = CGAL_bof::internal;
namespace bp = CGAL_bof::parameters;
using CGAL_bof::Srv_matrix;

const std::size_t T = 100;

Srv_matrix level_curve_like(bi::Random& rng)
{
  const double f = rng.uniform();
  const int family = f < 0.45 ? 0 : (f < 0.8 ? 1 : 2);
  const bi::Fourier_closed_curve c = bi::random_level_curve(rng, family);
  const int crossings = 16 + int(rng.below(65));
  std::vector<Eigen::Vector3d> p;
  const double phase = rng.uniform();
  for(int i = 0; i < crossings; ++i)
  {
    const double x = rng.normal(0, 0.004), y = rng.normal(0, 0.004), z = rng.normal(0, 0.004);
    p.push_back(c.point((double(i) + phase) / double(crossings)) + Eigen::Vector3d(x, y, z));
  }
  const CGAL_bof::Closed_curve_3 r = bi::resample_closed_polyline(p, T, "benchmark curve");
  const Eigen::Matrix3d R = bi::random_rotation(rng);
  Srv_matrix q = CGAL_bof::curve_to_srv(R * CGAL_bof::circular_shift(r.samples(), Eigen::Index(rng.below(T))));
  CGAL_bof::normalize_srv(q);
  return q;
}

struct Pair_set
{
  std::vector<Srv_matrix> srv;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
};

Pair_set make_pairs(unsigned seed, std::size_t curves, std::size_t pairs)
{
  bi::Random rng(seed);
  Pair_set s;
  for(std::size_t i = 0; i < curves; ++i) s.srv.push_back(level_curve_like(rng));
  while(s.pairs.size() < pairs)
  {
    const std::size_t a = rng.below(curves), b = rng.below(curves);
    if(a != b) s.pairs.emplace_back(a, b);
  }
  return s;
}

const Pair_set& benchmark_pairs()
{
  static const Pair_set s = make_pairs(1, 64, 64);
  return s;
}

void run_pairs(benchmark::State& state, const CGAL_bof::Elastic_closed_curve_distance& d)
{
  const Pair_set& s = benchmark_pairs();
  CGAL_bof::Elastic_alignment_workspace ws;
  std::size_t i = 0;
  for(auto _ : state)
  {
    const auto& p = s.pairs[i++ % s.pairs.size()];
    benchmark::DoNotOptimize(d.distance(s.srv[p.first], s.srv[p.second], ws));
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));
}

void BM_fast_pair(benchmark::State& state) { run_pairs(state, CGAL_bof::Elastic_closed_curve_distance()); }
void BM_exhaustive_pair(benchmark::State& state)
{
  run_pairs(state, CGAL_bof::Elastic_closed_curve_distance(bp::seed_search(CGAL_bof::Seed_search::EXHAUSTIVE)));
}
void BM_reference_pair(benchmark::State& state)
{
  run_pairs(state, CGAL_bof::Elastic_closed_curve_distance(CGAL_bof::Elastic_curve_distance_options::reference()));
}
void BM_rigid_pair(benchmark::State& state)
{
  run_pairs(state, CGAL_bof::Elastic_closed_curve_distance(bp::use_reparametrization(false)));
}

// What the vocabulary stage does ~30 000 times: align a curve to a fixed mean, reusing buffers.
void BM_align_to_mean(benchmark::State& state)
{
  const Pair_set& s = benchmark_pairs();
  const CGAL_bof::Elastic_closed_curve_distance d;
  CGAL_bof::Elastic_alignment_workspace ws;
  CGAL_bof::Curve_alignment a;
  std::size_t i = 1;
  for(auto _ : state)
  {
    d.align_to(s.srv[0], s.srv[i++ % s.srv.size()], a, ws);
    benchmark::DoNotOptimize(a.distance);
  }
}

void BM_shift_scan(benchmark::State& state)
{
  const Pair_set& s = benchmark_pairs();
  bi::Shift_scan_buffers buf;
  std::vector<double> scores;
  std::size_t i = 0;
  for(auto _ : state)
  {
    const auto& p = s.pairs[i++ % s.pairs.size()];
    bi::scan_circular_shifts(s.srv[p.first], s.srv[p.second], false, buf, scores);
    benchmark::DoNotOptimize(scores.data());
  }
}

// One DP: neighbourhood state.range(0), band state.range(1) percent of T.
void BM_dynamic_programme(benchmark::State& state)
{
  const Pair_set& s = benchmark_pairs();
  const bi::Dp_steps steps(int(state.range(0)));
  const int band = int(std::ceil(double(state.range(1)) / 100.0 * double(T)));
  bi::Dp_buffers buf;
  std::vector<double> P(T * T), gamma;
  std::size_t i = 0;
  for(auto _ : state)
  {
    const auto& p = s.pairs[i++ % s.pairs.size()];
    Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(P.data(), Eigen::Index(T), Eigen::Index(T)) =
        s.srv[p.first].transpose() * s.srv[p.second];
    benchmark::DoNotOptimize(bi::dp_reparametrization(P.data(), int(T), steps, band, buf, gamma));
  }
}

void BM_karcher_mean_32_curves(benchmark::State& state)
{
  const Pair_set& s = benchmark_pairs();
  const std::vector<Srv_matrix> qs(s.srv.begin(), s.srv.begin() + 32);
  for(auto _ : state) benchmark::DoNotOptimize(CGAL_bof::karcher_mean(qs, bp::number_of_iterations(5)).mean.data());
}

BENCHMARK(BM_fast_pair)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_exhaustive_pair)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_reference_pair)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_rigid_pair)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_align_to_mean)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_shift_scan)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dynamic_programme)->Args({5, 25})->Args({7, 100})->Args({10, 100})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_karcher_mean_32_curves)->Unit(benchmark::kMillisecond);

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The fast vs exhaustive comparison over random pairs.
void run_driver(std::size_t npairs, unsigned seed)
{
  const Pair_set s = make_pairs(seed, 200, npairs);
  const CGAL_bof::Elastic_closed_curve_distance fast;
  const CGAL_bof::Elastic_closed_curve_distance exhaustive(bp::seed_search(CGAL_bof::Seed_search::EXHAUSTIVE));
  CGAL_bof::Elastic_alignment_workspace ws;
  std::vector<double> tf, te, ratio, rel;
  std::size_t above = 0;
  double sum_f = 0, sum_e = 0;
  typedef std::chrono::steady_clock clock;
  for(std::size_t i = 0; i < s.pairs.size(); ++i)
  {
    const Srv_matrix& a = s.srv[s.pairs[i].first];
    const Srv_matrix& b = s.srv[s.pairs[i].second];
    const auto t0 = clock::now();
    const double df = fast.distance(a, b, ws);
    const auto t1 = clock::now();
    const double de = exhaustive.distance(a, b, ws);
    const auto t2 = clock::now();
    tf.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    te.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    ratio.push_back(te.back() / tf.back());
    rel.push_back((df - de) / std::max(de, 1e-12));
    if(df > 1.01 * de) ++above;
    sum_f += df;
    sum_e += de;
    if((i + 1) % 50 == 0) std::fprintf(stderr, "  %zu / %zu pairs\n", i + 1, s.pairs.size());
  }
  const double n = double(s.pairs.size());
  std::printf("\nFast vs exhaustive elastic distance, T = %zu, %zu random pairs of level-curve-like curves, one core\n",
              T, s.pairs.size());
  std::printf("| quantity | value | target |\n|---|---|---|\n");
  std::printf("| fast mode, median time per pair | %.3f ms | <= 3 ms |\n", median(tf));
  std::printf("| exhaustive mode, median time per pair | %.1f ms | |\n", median(te));
  std::printf("| ratio of the medians (exhaustive / fast) | %.0fx | >= 50x |\n", median(te) / median(tf));
  std::printf("| median of the per-pair ratios | %.0fx | |\n", median(ratio));
  std::printf("| pairs with fast <= 1.01 x exhaustive | %.1f%% | >= 95%% |\n", 100.0 * (n - double(above)) / n);
  std::printf("| pairs with fast < 0.99 x exhaustive (fast better) | %.1f%% | |\n",
              100.0 * double(std::count_if(rel.begin(), rel.end(), [](double r) { return r < -0.01; })) / n);
  std::printf("| largest relative excess of fast over exhaustive | %.2f%% | |\n",
              100.0 * *std::max_element(rel.begin(), rel.end()));
  std::printf("| mean distance fast / exhaustive | %.4f / %.4f rad | |\n", sum_f / n, sum_e / n);
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t pairs = 300;
  unsigned seed = 2026;
  bool driver = true, benchmarks = true;
  std::vector<char*> rest;
  for(int i = 0; i < argc; ++i)
  {
    if(std::strncmp(argv[i], "--pairs=", 8) == 0)
      pairs = std::size_t(std::stoul(argv[i] + 8));
    else if(std::strncmp(argv[i], "--seed=", 7) == 0)
      seed = unsigned(std::stoul(argv[i] + 7));
    else if(std::strcmp(argv[i], "--no-driver") == 0)
      driver = false;
    else if(std::strcmp(argv[i], "--driver-only") == 0)
      benchmarks = false;
    else
      rest.push_back(argv[i]);
  }
  int rest_argc = int(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if(benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  if(benchmarks) benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if(driver) run_driver(pairs, seed);
  return 0;
}
