// Google Benchmark of stage 1 on procedural meshes (jittered torus grids of N x N vertices):
// cotangent assembly, and the eigensolve (CGAL_bof::Spectra_traits) for k = 100 and 200.
// Run: build/release/benchmark/bm_spectral [--benchmark_filter=Eigen]
// For the comparison with scipy and with the SparseLU setup on the same matrices, see
// benchmark/compare_eigensolvers.py.
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static Mesh jittered_torus(std::size_t n)
{
  Mesh tm;
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double pi = 3.14159265358979323846, R = 1.0, r = 0.4;
  std::vector<Mesh::Vertex_index> id(n * n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      const double u = 2 * pi * (double(i) + jitter(gen)) / double(n), v = 2 * pi * (double(j) + jitter(gen)) / double(n);
      id[i * n + j] = tm.add_vertex(K::Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      auto a = id[i * n + j], b = id[((i + 1) % n) * n + j], c = id[((i + 1) % n) * n + (j + 1) % n], d = id[i * n + (j + 1) % n];
      tm.add_face(a, b, c);
      tm.add_face(a, c, d);
    }
  return tm;
}

static void BM_CotangentAssembly(benchmark::State& state)
{
  const Mesh tm = jittered_torus(static_cast<std::size_t>(state.range(0)));
  Eigen::SparseMatrix<double> S, M;
  for(auto _ : state)
  {
    CGAL_bof::cotangent_laplacian(tm, S, M);
    benchmark::DoNotOptimize(S.nonZeros());
  }
  state.counters["vertices"] = double(num_vertices(tm));
}
BENCHMARK(BM_CotangentAssembly)->Arg(100)->Arg(224)->Unit(benchmark::kMillisecond);

static void BM_Eigensolve(benchmark::State& state)
{
  const Mesh tm = jittered_torus(static_cast<std::size_t>(state.range(0)));
  const std::size_t k = static_cast<std::size_t>(state.range(1));
  Eigen::SparseMatrix<double> S, M;
  const double area = CGAL_bof::cotangent_laplacian(tm, S, M);
  M /= area;
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  CGAL_bof::Eigensolver_report report;
  for(auto _ : state)
  {
    CGAL_bof::Spectra_traits().solve_generalized_eigenproblem(S, M, k, values, vectors, &report);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["vertices"] = double(num_vertices(tm));
  state.counters["solves"] = double(report.operations);
  state.counters["pairs_computed"] = double(report.computed);
}
BENCHMARK(BM_Eigensolve)->Args({100, 100})->Args({100, 200})->Args({224, 100})->Args({224, 200})
    ->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
