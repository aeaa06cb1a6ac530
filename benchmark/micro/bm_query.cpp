// Google Benchmark of one query against an index, stage by stage: read and prepare the mesh, its
// eigenbasis, its closed curves (feature points, mapping function, level curves), the encoding by
// each method of the index, and the exact search; then the whole library call of a query
// (describe_shape_file() + Shape_index::query(), method 0), which the stages add up to within the
// run-to-run variation of the eigensolve and the encoding.
//   bm_query INDEX MESH [--target-vertices N] [--benchmark_...]
// With --target-vertices every stage runs on the mesh simplified to about N vertices
// (simplify_triangle_mesh(), timed in ReadAndPrepare).
// e.g. an index of the 200 models of shrec10_nonrigid and a mesh it does not hold (README):
//   build/release/tools/bof index ../shared/data/shrec10_nonrigid/meshes -o nonrigid.bofidx --methods bof,hks-bof,shapedna
//   build/release/benchmark/bm_query nonrigid.bofidx ../shared/data/mcgill_3dsb/meshes/b1.off
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Level_curves/extract_shape_curves.h>
#include <CGAL_bof/Preparation/read_triangle_mesh.h>
#include <CGAL_bof/Preparation/simplify_triangle_mesh.h>
#include <CGAL_bof/Spectral/compute_laplace_beltrami_eigenbasis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <benchmark/benchmark.h>

#include <iostream>
#include <iterator>
#include <string>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

static std::string index_file, mesh_file;
static std::size_t target_vertices = 0;

static void read_mesh(Mesh& tm)
{
  CGAL_bof::read_triangle_mesh(mesh_file, tm);
  CGAL_bof::simplify_triangle_mesh(tm, target_vertices);
}

static const CGAL_bof::Shape_index& the_index()
{
  static const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(index_file);
  return index;
}

static const CGAL_bof::Shape_description& the_query()
{
  static const CGAL_bof::Shape_description d =
      CGAL_bof::describe_shape_file(mesh_file, CGAL_bof::parameters::target_vertices(target_vertices));
  return d;
}

static void BM_ReadAndPrepare(benchmark::State& state)
{
  for(auto _ : state)
  {
    Mesh tm;
    read_mesh(tm);
    benchmark::DoNotOptimize(tm.number_of_vertices());
  }
}

static void BM_Eigenbasis(benchmark::State& state)
{
  Mesh tm;
  read_mesh(tm);
  for(auto _ : state) benchmark::DoNotOptimize(CGAL_bof::compute_laplace_beltrami_eigenbasis(tm).size());
  state.counters["vertices"] = double(tm.number_of_vertices());
}

static void BM_Curves(benchmark::State& state)
{
  Mesh tm;
  read_mesh(tm);
  const CGAL_bof::Laplace_beltrami_eigenbasis basis = CGAL_bof::compute_laplace_beltrami_eigenbasis(tm);
  for(auto _ : state)
  {
    std::vector<CGAL_bof::Closed_curve_3> curves;
    CGAL_bof::extract_shape_curves(tm, basis, std::back_inserter(curves));
    benchmark::DoNotOptimize(curves.size());
  }
}

static void BM_Encode(benchmark::State& state)
{
  const CGAL_bof::Shape_encoder& e = the_index().encoder(std::size_t(state.range(0)));
  for(auto _ : state) benchmark::DoNotOptimize(e.encode(the_query()).size());
  state.SetLabel(e.specification() + ", " + std::to_string(the_query().curves.size()) + " curves");
}

static void BM_Search(benchmark::State& state)
{
  const std::size_t m = std::size_t(state.range(0));
  const std::vector<float> x = the_index().encoder(m).encode(the_query());
  for(auto _ : state) benchmark::DoNotOptimize(the_index().query_vector(x, 10, m, 1).size());
  state.SetLabel(the_index().encoder(m).specification() + ", " + std::to_string(the_index().size()) + " models, 1 thread");
}

static void BM_WholeQuery(benchmark::State& state)
{
  for(auto _ : state)
    benchmark::DoNotOptimize(
        the_index().query(CGAL_bof::describe_shape_file(mesh_file, CGAL_bof::parameters::target_vertices(target_vertices)), 10, 0, 1).size());
  state.SetLabel("describe_shape_file() + Shape_index::query(), method " + the_index().encoder(0).specification());
}

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if(argc == 5 && std::string(argv[3]) == "--target-vertices")
  {
    target_vertices = std::stoul(argv[4]);
    argc = 3;
  }
  if(argc != 3)
  {
    std::cerr << "usage: bm_query INDEX MESH [--target-vertices N] [--benchmark_...]\n";
    return 2;
  }
  index_file = argv[1];
  mesh_file = argv[2];
  try
  {
    the_index();
    the_query();
  }
  catch(const std::exception& e)
  {
    std::cerr << "bm_query: " << e.what() << "\n";
    return 1;
  }
  benchmark::RegisterBenchmark("ReadAndPrepare", BM_ReadAndPrepare)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Eigenbasis", BM_Eigenbasis)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Curves", BM_Curves)->Unit(benchmark::kMillisecond);
  for(std::size_t m = 0; m < the_index().number_of_methods(); ++m)
  {
    benchmark::RegisterBenchmark(("Encode/" + the_index().encoder(m).specification()).c_str(), BM_Encode)
        ->Arg(std::int64_t(m))->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Search/" + the_index().encoder(m).specification()).c_str(), BM_Search)
        ->Arg(std::int64_t(m))->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("WholeQuery", BM_WholeQuery)->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
